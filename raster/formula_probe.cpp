#include "raster/formula_probe.h"

#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "raster/gl.h"
#include "raster/gl_check.h"
#include "raster/gl_context.h"
#include "raster/gl_object.h"
#include "raster/program.h"
#include "raster/render_targets.h"
#include "raster/shader_source.h"

namespace shadecheck::raster {

struct FormulaProbe::State {
    State()
        : inputTexture(GlObject::create(GlKind::texture)), emptyVertexArray(GlObject::create(GlKind::vertexArray)) {
        glBindTexture(GL_TEXTURE_2D, inputTexture.get());
        // No mipmaps: the default minification filter would leave the texture
        // incomplete, and texelFetch of an incomplete texture returns zeros.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        checkGl("creating the probe's input texture");
    }

    GLuint program(const ProbeKernel& kernel) {
        const auto key = std::make_pair(kernel.name, kernel.glsl);
        auto found = programs.find(key);
        if (found != programs.end()) return found->second.get();
        GlObject built = buildProgram("probe " + kernel.name,
                                      probeSources(kernel.name, kernel.glsl, kernel.inputVec4s,
                                                   kernel.outputVec4s, recordsPerRow));
        return programs.emplace(key, std::move(built)).first->second.get();
    }

    RenderTargets& targetsFor(int outputs) {
        auto found = targets.find(outputs);
        if (found == targets.end()) found = targets.emplace(outputs, RenderTargets(outputs)).first;
        return found->second;
    }

    GlObject inputTexture;
    GlObject emptyVertexArray;  // the core profile draws only with a vertex array bound
    std::map<std::pair<std::string, std::string>, GlObject> programs;
    std::map<int, RenderTargets> targets;  // by output count
    std::vector<glm::vec4> paddedInputs;
    ReadbackBuffer staging;
};

FormulaProbe::FormulaProbe() = default;
FormulaProbe::~FormulaProbe() = default;

std::vector<glm::vec4> FormulaProbe::evaluate(const ProbeKernel& kernel, std::span<const glm::vec4> inputs) {
    if (kernel.inputVec4s < 1 || kernel.inputVec4s > 16 || kernel.outputVec4s < 1 || kernel.outputVec4s > 8) {
        throw std::invalid_argument("probe kernel '" + kernel.name + "': 1..16 input and 1..8 output vec4s");
    }
    const std::size_t k = static_cast<std::size_t>(kernel.inputVec4s);
    if (inputs.size() % k != 0) {
        throw std::invalid_argument("probe kernel '" + kernel.name + "': the inputs are not whole records");
    }
    const std::size_t records = inputs.size() / k;
    if (records == 0) return {};
    const std::size_t perRow = static_cast<std::size_t>(recordsPerRow);
    const std::size_t rows = (records + perRow - 1) / perRow;

    const GlContextInfo& info = ensureGlContext();
    if (!state) state = std::make_unique<State>();
    if (rows > static_cast<std::size_t>(info.maxTextureSize) ||
        perRow * k > static_cast<std::size_t>(info.maxTextureSize)) {
        throw std::invalid_argument("probe kernel '" + kernel.name + "': too many records for one texture");
    }
    const GLuint programName = state->program(kernel);

    // Record r at pixel (r % perRow, r / perRow): its vec4s are texels
    // (r % perRow) * k .. + k - 1 of row r / perRow. The last row is padded.
    state->paddedInputs.assign(inputs.begin(), inputs.end());
    state->paddedInputs.resize(rows * perRow * k, glm::vec4(0.0f));
    glBindTexture(GL_TEXTURE_2D, state->inputTexture.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, static_cast<GLsizei>(perRow * k), static_cast<GLsizei>(rows), 0,
                 GL_RGBA, GL_FLOAT, state->paddedInputs.data());
    checkGl("uploading the probe inputs");

    RenderTargets& targets = state->targetsFor(kernel.outputVec4s);
    targets.resize(recordsPerRow, static_cast<int>(rows));
    std::vector<glm::vec4> clear(static_cast<std::size_t>(kernel.outputVec4s), glm::vec4(0.0f));
    targets.bindAndClear(clear);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glUseProgram(programName);
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(uniformLocation(programName, "probeInputs"), 0);
    glBindVertexArray(state->emptyVertexArray.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();
    checkGl("drawing the probe");
    glBindVertexArray(0);
    glUseProgram(0);

    const std::size_t m = static_cast<std::size_t>(kernel.outputVec4s);
    std::vector<glm::vec4> outputs(records * m);
    for (std::size_t j = 0; j < m; ++j) {
        targets.read(static_cast<int>(j), state->staging);
        // The probe's rows are its own (no image): GL row y holds records y * perRow...
        for (std::size_t r = 0; r < records; ++r) {
            const float* texel = state->staging.data() + 4 * r;
            outputs[r * m + j] = glm::vec4(texel[0], texel[1], texel[2], texel[3]);
        }
    }
    return outputs;
}

}  // namespace shadecheck::raster
