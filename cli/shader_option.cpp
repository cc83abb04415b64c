#include "cli/shader_option.h"

#include <iostream>

#include "verify/shader_scenes.h"

namespace shadecheck::cli {

void ShaderOption::addTo(CLI::App& command) {
    command.add_option("--shader", shader,
                       "Check your own fragment shader: each scene rendered through it (GLSL 3.30 core) and compared "
                       "with the tracer's Phong, as for ours (docs/SHADER_INTERFACES.md); one case per scene");
    command.add_option("--vertex", vertex, "The vertex shader for --shader (default: the interface's own)")
        ->needs("--shader");
    command.add_option("--interface", shaderInterface,
                       "The uniforms --shader is fed through: hw2 or lecture (default: detected from the declared "
                       "uniforms)")
        ->needs("--shader")
        ->check(CLI::IsMember({"hw2", "lecture"}));
}

std::optional<raster::UserProgram> ShaderOption::load(const CLI::App& command, bool quiet) const {
    if (shader.empty()) return std::nullopt;
    if (command.count("--modes") > 0) {
        throw CLI::ValidationError("--modes", "does not apply with --shader (the program is the one mode)");
    }
    raster::UserProgram program = raster::loadUserProgram(shader, vertex, raster::parseShaderInterface(shaderInterface));
    if (!quiet) std::cout << "shader: " << shader << ": " << program.interfaceChoice << "\n";
    return program;
}

std::vector<verify::SceneInput> scenesToRun(const SceneOptions& parse, const std::vector<std::string>& paths,
                                            const std::optional<raster::UserProgram>& shader, bool quiet) {
    if (!paths.empty()) return parse.readSceneBatch(paths);
    if (!shader) throw CLI::ValidationError("scenes", "give at least one scene file (only --shader has a shipped set)");
    std::vector<verify::SceneInput> inputs = verify::readShippedShaderScenes(shader->shaderInterface, parse.parseOptions());
    if (!quiet) {
        std::cout << "scenes: the shader check's shipped set for " << raster::toString(shader->shaderInterface) << ":";
        for (const verify::SceneInput& input : inputs) std::cout << " " << input.path;
        std::cout << "\n";
    }
    return inputs;
}

}  // namespace shadecheck::cli
