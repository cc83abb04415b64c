// Runs GLSL code on arrays of inputs: the shading formulas as llvmpipe computes them.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace shadecheck::raster {

// A GLSL function, compiled after shading/blinn_phong.glsl (so it may call every
// formula), with the signature
//     void probeKernel(vec4 inputs[PROBE_INPUTS], out vec4 outputs[PROBE_OUTPUTS])
// PROBE_INPUTS = inputVec4s and PROBE_OUTPUTS = outputVec4s are #defines.
struct ProbeKernel {
    std::string name;      // names it in compile errors, and keys the program cache
    std::string glsl;
    int inputVec4s = 1;    // 1..16
    int outputVec4s = 1;   // 1..8 (GL_MAX_DRAW_BUFFERS on llvmpipe)
};

// Evaluates a kernel once per record, one fragment per record: the inputs go in an
// RGBA32F texture read with texelFetch (exact), the outputs come back from RGBA32F
// render targets (unclamped, exact). So what it measures is the arithmetic of the
// kernel itself, as llvmpipe compiles it: the "numeric regression of shading
// formulas" use of shadecheck in its purest form. Uses the process's GL context.
class FormulaProbe {
public:
    FormulaProbe();
    ~FormulaProbe();
    FormulaProbe(const FormulaProbe&) = delete;
    FormulaProbe& operator=(const FormulaProbe&) = delete;

    // inputs holds records * inputVec4s vec4s, record r's k-th at r * inputVec4s + k;
    // the result holds records * outputVec4s vec4s in the same order. Throws
    // ShaderError (raster/program.h) if the kernel does not compile, and
    // std::invalid_argument for a size that does not fit the kernel.
    std::vector<glm::vec4> evaluate(const ProbeKernel& kernel, std::span<const glm::vec4> inputs);

    static constexpr int recordsPerRow = 256;

private:
    struct State;
    std::unique_ptr<State> state;
};

}  // namespace shadecheck::raster
