// GLSL source assembly: the version line, specialisation #defines and embedded files.
#pragma once

#include <compare>
#include <string>
#include <string_view>
#include <vector>

#include "raster/embedded_source.h"
#include "scenes/scene.h"

namespace shadecheck::raster {

// The source of one shader stage, kept as named pieces so that a driver message
// "0:214(7): error" can be traced to the file and line it came from. The pieces are
// joined as they are (each ending in a newline) and the driver's line number is
// mapped back by counting lines: Mesa reports every message as source string 0,
// whatever `#line L S` says (measured with Mesa 22.3.6), so #line is not used.
class ShaderSource {
public:
    // The first piece: "#version 330 core" and the #defines.
    explicit ShaderSource(std::string preamble);

    void add(const EmbeddedSource& file);
    void add(std::string name, std::string text);  // e.g. a probe kernel

    // The text handed to glShaderSource.
    std::string text() const;

    // "shading/blinn_phong.glsl:57: <that line>" for line `line` (1-based) of
    // text(), or "" if there is no such line.
    std::string describeLine(int line) const;

private:
    struct Piece {
        std::string name;
        std::string text;
    };
    std::vector<Piece> pieces;
};

// What a program is for: a shading mode, or one of the benchmark's bare baselines
// (position transform and constant outputs; baselineIds also writes the two ids;
// baselinePhongInputs also interpolates Phong's eye-space position and normal and
// writes them to the P, Z and N layers, unnormalized and unlit).
enum class ProgramKind { flat, gouraud, phong, baseline, baselineIds, baselinePhongInputs };

constexpr bool isBaseline(ProgramKind kind) {
    return kind == ProgramKind::baseline || kind == ProgramKind::baselineIds ||
           kind == ProgramKind::baselinePhongInputs;
}

ProgramKind programKindFor(scenes::ShadingMode mode);
std::string_view toString(ProgramKind kind);

// What a surface program is specialised for; programs are cached by it. Two scenes
// with the same counts and flags share a program (the light data are uniforms).
struct ProgramKey {
    ProgramKind kind = ProgramKind::phong;
    int directionalLights = 0;
    int pointLights = 0;
    int spotLights = 0;
    bool attenuation = false;  // the scene calls for attenuation (Effects::attenuation)

    auto operator<=>(const ProgramKey&) const = default;
};

// The key for rendering `scene` in `kind`. The baselines ignore the lights.
ProgramKey programKeyFor(const scenes::Scene& scene, ProgramKind kind);

// "phong 1d 2p 0s attenuation", for error messages and logs.
std::string describe(const ProgramKey& key);

struct StageSources {
    ShaderSource vertex;
    ShaderSource fragment;
};

struct Mutation;

// The two stages of the surface (or baseline) program for key: GLSL 3.30 core, with
// shading/blinn_phong.glsl embedded verbatim and the specialisation as #defines.
// With a mutation (raster/mutation.h, for mutation testing only), each piece of a
// surface program is its text with the mutation's edits applied (the pieces keep
// their names, so driver messages still point at the file); the baselines carry no
// shading and take none. Throws std::logic_error for an edit that does not apply.
StageSources surfaceSources(const ProgramKey& key, const Mutation* mutation = nullptr);

// The probe's stages: a full-screen triangle and probe.frag, with the kernel (GLSL
// text defining probeKernel) embedded after the formulas. See formula_probe.h.
StageSources probeSources(std::string_view kernelName, std::string_view kernel,
                          int inputVec4s, int outputVec4s, int recordsPerRow);

}  // namespace shadecheck::raster
