#include "cli/scene_options.h"

#include <charconv>
#include <iostream>

#include "scenes/tessellation.h"

namespace shadecheck::cli {

void SceneOptions::addTo(CLI::App& command) {
    command.add_option("scene", path, "Scene file (CSE167 hw2 or hw3 language)")->required();
    addParseOptionsTo(command);
}

void SceneOptions::addParseOptionsTo(CLI::App& command, bool withTessellation) {
    command.add_option("--dialect", dialect, "Force the scene dialect instead of detecting it")
        ->check(CLI::IsMember({"hw2", "hw3"}));
    if (withTessellation) {
        command.add_option("--tessellation", tessellation, "Sphere and teapot tessellation level (segments per quarter turn)")
            ->check(CLI::Range(1, scenes::maxTessellationLevel));
    }
    command.add_option("--size", size, "Image size WxH, overriding the scene's 'size'");
    memory.addTo(command);
}

scenes::ParseOptions SceneOptions::parseOptions() const {
    scenes::ParseOptions options;
    if (dialect == "hw2") options.dialect = scenes::Dialect::hw2;
    if (dialect == "hw3") options.dialect = scenes::Dialect::hw3;
    options.tessellationLevel = tessellation;
    if (!size.empty()) {
        int width = 0;
        int height = 0;
        std::size_t x = size.find('x');
        const char* begin = size.data();
        const char* end = begin + size.size();
        bool ok = x != std::string::npos &&
                  std::from_chars(begin, begin + x, width).ptr == begin + x &&
                  std::from_chars(begin + x + 1, end, height).ptr == end;
        if (!ok || width < 1 || height < 1 || width > scenes::maxImageSide || height > scenes::maxImageSide ||
            static_cast<long long>(width) * height > scenes::maxImagePixels) {
            throw CLI::ValidationError("--size", "expected WxH with each side in 1.." +
                                                     std::to_string(scenes::maxImageSide) + " and at most " +
                                                     std::to_string(scenes::maxImagePixels) + " pixels, got '" +
                                                     size + "'");
        }
        options.width = width;
        options.height = height;
    }
    return options;
}

std::vector<verify::SceneInput> SceneOptions::readSceneBatch(const std::vector<std::string>& paths) const {
    std::vector<verify::SceneInput> inputs = verify::readSceneBatch(paths, parseOptions());
    for (const verify::SceneInput& input : inputs) {
        if (!input.scene) std::cerr << input.error << "\n";
    }
    return inputs;
}

std::vector<scenes::ShadingMode> parseModesOption(const std::vector<std::string>& words) {
    std::vector<scenes::ShadingMode> modes;
    for (const std::string& word : words) {
        auto mode = scenes::parseShadingMode(word);
        if (!mode) throw CLI::ValidationError("--modes", "expected flat, gouraud or phong, got '" + word + "'");
        modes.push_back(*mode);
    }
    return modes;
}

}  // namespace shadecheck::cli
