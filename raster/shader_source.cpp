#include "raster/shader_source.h"

#include <algorithm>
#include <stdexcept>

#include "raster/glsl_sources.h"
#include "raster/mutation.h"

namespace shadecheck::raster {

ShaderSource::ShaderSource(std::string preamble) {
    pieces.push_back({"(preamble)", std::move(preamble)});
}

void ShaderSource::add(const EmbeddedSource& file) {
    add(std::string(file.path), std::string(file.text));
}

void ShaderSource::add(std::string name, std::string text) {
    pieces.push_back({std::move(name), std::move(text)});
}

std::string ShaderSource::text() const {
    std::string all;
    for (const Piece& piece : pieces) {
        all += piece.text;
        if (!piece.text.empty() && piece.text.back() != '\n') all += '\n';
    }
    return all;
}

std::string ShaderSource::describeLine(int line) const {
    if (line < 1) return {};
    int first = 1;  // the joined text's line number of the piece's first line
    for (const Piece& piece : pieces) {
        // Lines in the piece, counting an unterminated last line (text() ends it).
        int count = static_cast<int>(std::count(piece.text.begin(), piece.text.end(), '\n'));
        if (!piece.text.empty() && piece.text.back() != '\n') ++count;
        if (line < first + count) {
            std::size_t start = 0;
            for (int i = first; i < line; ++i) start = piece.text.find('\n', start) + 1;
            const std::size_t end = piece.text.find('\n', start);
            const std::string content =
                piece.text.substr(start, end == std::string::npos ? std::string::npos : end - start);
            return piece.name + ":" + std::to_string(line - first + 1) + ": " + content;
        }
        first += count;
    }
    return {};
}

ProgramKind programKindFor(scenes::ShadingMode mode) {
    switch (mode) {
        case scenes::ShadingMode::flat: return ProgramKind::flat;
        case scenes::ShadingMode::gouraud: return ProgramKind::gouraud;
        case scenes::ShadingMode::phong: return ProgramKind::phong;
    }
    throw std::invalid_argument("unknown shading mode");
}

std::string_view toString(ProgramKind kind) {
    switch (kind) {
        case ProgramKind::flat: return "flat";
        case ProgramKind::gouraud: return "gouraud";
        case ProgramKind::phong: return "phong";
        case ProgramKind::baseline: return "baseline";
        case ProgramKind::baselineIds: return "baseline with ids";
        case ProgramKind::baselinePhongInputs: return "baseline with ids and Phong's inputs";
    }
    return "?";
}

ProgramKey programKeyFor(const scenes::Scene& scene, ProgramKind kind) {
    ProgramKey key;
    key.kind = kind;
    if (isBaseline(kind)) return key;
    for (const scenes::Light& light : scene.lights) {
        switch (light.type) {
            case scenes::LightType::directional: ++key.directionalLights; break;
            case scenes::LightType::point: ++key.pointLights; break;
            case scenes::LightType::spot: ++key.spotLights; break;
        }
    }
    key.attenuation = scene.effects.attenuation;
    return key;
}

std::string describe(const ProgramKey& key) {
    std::string text(toString(key.kind));
    text += " " + std::to_string(key.directionalLights) + "d";
    text += " " + std::to_string(key.pointLights) + "p";
    text += " " + std::to_string(key.spotLights) + "s";
    if (key.attenuation) text += " attenuation";
    return text;
}

namespace {

std::string define(std::string_view name, int value) {
    return "#define " + std::string(name) + " " + std::to_string(value) + "\n";
}

// The #version line and the specialisation, shared by both stages of a program.
std::string preamble(const ProgramKey& key, std::string_view interfaceDirection) {
    std::string text = "#version 330 core\n";
    text += define("SHADING_FLAT", key.kind == ProgramKind::flat);
    text += define("SHADING_GOURAUD", key.kind == ProgramKind::gouraud);
    text += define("SHADING_PHONG", key.kind == ProgramKind::phong);
    text += define("DIRECTIONAL_LIGHTS", key.directionalLights);
    text += define("POINT_LIGHTS", key.pointLights);
    text += define("SPOT_LIGHTS", key.spotLights);
    text += define("ATTENUATION", key.attenuation);
    text += define("BASELINE_IDS", key.kind == ProgramKind::baselineIds ||
                                       key.kind == ProgramKind::baselinePhongInputs);
    text += define("BASELINE_PHONG_INPUTS", key.kind == ProgramKind::baselinePhongInputs);
    text += "#define INTERFACE " + std::string(interfaceDirection) + "\n";
    return text;
}

}  // namespace

StageSources surfaceSources(const ProgramKey& key, const Mutation* mutation) {
    StageSources sources{ShaderSource(preamble(key, "out")), ShaderSource(preamble(key, "in"))};
    if (isBaseline(key.kind)) {
        for (ShaderSource* stage : {&sources.vertex, &sources.fragment}) {
            stage->add(glsl::uniforms);
            // Phong's interface (all SHADING_* are 0: position and normal, smooth).
            if (key.kind == ProgramKind::baselinePhongInputs) stage->add(glsl::interface);
        }
        sources.vertex.add(glsl::baselineVertex);
        sources.fragment.add(glsl::baselineFragment);
        return sources;
    }
    if (mutation) checkEdits(*mutation);
    // The normal build adds the embedded text itself; only a mutant's pieces are copies.
    auto add = [mutation](ShaderSource& stage, const EmbeddedSource& piece) {
        if (mutation) {
            stage.add(std::string(piece.path), applyEdits(*mutation, piece.path, piece.text));
        } else {
            stage.add(piece);
        }
    };
    for (ShaderSource* stage : {&sources.vertex, &sources.fragment}) {
        add(*stage, glsl::blinnPhong);
        add(*stage, glsl::uniforms);
        add(*stage, glsl::lighting);
        add(*stage, glsl::interface);
    }
    add(sources.vertex, glsl::surfaceVertex);
    add(sources.fragment, glsl::surfaceFragment);
    return sources;
}

StageSources probeSources(std::string_view kernelName, std::string_view kernel,
                          int inputVec4s, int outputVec4s, int recordsPerRow) {
    std::string fragmentPreamble = "#version 330 core\n";
    fragmentPreamble += define("PROBE_INPUTS", inputVec4s);
    fragmentPreamble += define("PROBE_OUTPUTS", outputVec4s);
    fragmentPreamble += define("RECORDS_PER_ROW", recordsPerRow);
    StageSources sources{ShaderSource("#version 330 core\n"), ShaderSource(fragmentPreamble)};
    sources.vertex.add(glsl::fullscreenVertex);
    sources.fragment.add(glsl::blinnPhong);
    sources.fragment.add(glsl::probeFragment);
    sources.fragment.add(std::string(kernelName), std::string(kernel));
    return sources;
}

}  // namespace shadecheck::raster
