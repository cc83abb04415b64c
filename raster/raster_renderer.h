// The OpenGL (GLSL 3.30 core on OSMesa/llvmpipe) renderer: flat, Gouraud and Phong.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "image/frame.h"
#include "image/provenance.h"
#include "raster/shader_source.h"
#include "scenes/scene.h"

namespace shadecheck::raster {

struct Mutation;
struct UserProgram;

// Wall-clock milliseconds of each stage of one render.
struct RasterTimings {
    double setupMs = 0.0;     // context (first use only), program build (first use of a
                              // specialisation only) and render targets (on a size change)
    double uploadMs = 0.0;    // vertex, index and uniform buffers
    double drawMs = 0.0;      // clears and draw calls, finished (glFinish)
    double readbackMs = 0.0;  // glReadPixels of every render target into the Frame
};

// One offscreen GL context for the process (raster/gl_context.h), created on first use
// and reused across frames, scenes and renderers. A renderer keeps its programs (one
// per specialisation, see raster/shader_source.h), render targets and buffers between
// renders. Not thread-safe: render from one thread.
class RasterRenderer {
public:
    RasterRenderer();
    ~RasterRenderer();
    RasterRenderer(const RasterRenderer&) = delete;
    RasterRenderer& operator=(const RasterRenderer&) = delete;

    // The effects this pipeline renders when a scene calls for them: attenuation and
    // spot lights are per-fragment terms; shadows and reflection need rays it has not.
    static constexpr scenes::Effects renderedEffects() { return {.attenuation = true, .spotLights = true}; }

    // Renders the scene at scene.width x scene.height in the given mode into a frame
    // with the channels of image/aov.h. Throws std::runtime_error with the driver's log
    // if a shader fails to compile or link, or on a GL error.
    image::Frame render(const scenes::Scene& scene, scenes::ShadingMode mode, RasterTimings* timings = nullptr);

    // As render(), into a frame made by image::aov::makeRenderFrame(scene.width,
    // scene.height) (or returned by an earlier render of the same size), so repeated
    // renders reuse its memory. Every channel is overwritten. Throws
    // std::invalid_argument if the frame's size differs from the scene's, and
    // std::out_of_range if it lacks a channel.
    void renderInto(const scenes::Scene& scene, scenes::ShadingMode mode, image::Frame& frame,
                    RasterTimings* timings = nullptr);

    // The benchmark's bare draws: the same upload, render targets, depth test, draw calls
    // and readback as renderInto, but with a trivial program (ProgramKind::baseline:
    // position transform only, constant outputs): what llvmpipe itself needs for this
    // mesh and these targets. baselineIds also writes primID (gl_PrimitiveID) and
    // objectID, which costs llvmpipe a primitive-assembly pass of its own (see
    // baseline.frag); baselinePhongInputs also interpolates what Phong's fragment
    // shader reads (eye-space position and normal) and writes it out unlit. The
    // frame's contents are meaningless except coverage A, the ids and, for the last,
    // P and Z. Throws std::invalid_argument for a kind that is not a baseline.
    void renderBaseline(const scenes::Scene& scene, image::Frame& frame, RasterTimings* timings = nullptr,
                        ProgramKind kind = ProgramKind::baseline);

    // What a renderer holds, for the memory budget (verify/memory_budget.h): per pixel,
    // the render targets (aovTargets' RGBA32F attachments and the float depth, kept
    // between renders) and the staging of one attachment's readback; for a scene, its
    // vertices and indices on our side and again in the driver's buffers.
    static std::size_t targetBytesPerPixel();
    static std::size_t meshBytes(const scenes::Scene& scene);

    // Renders the scene's objects through a user's program (verify --shader): our Phong
    // pass first, for the layers the program does not write (ids, N, P, Z, terms), then
    // the program's pass with the same geometry, raster state and targets; its color
    // replaces R G B and its depth buffer gives coverage A (not its alpha), so a vertex
    // shader that puts vertices elsewhere shows as coverage. fillUnusedLightSlots: the
    // differential probe (raster/user_pass.h). Each program is built on first use and
    // kept (by its texts) for the renderer's life. Throws UserShaderError for a program that
    // does not compile, link or fit its interface.
    image::Frame renderUserProgram(const scenes::Scene& scene, const UserProgram& program,
                                   bool fillUnusedLightSlots = false, RasterTimings* timings = nullptr);

    // The user's pass alone: a frame of R G B and coverage A only, for the diagnosis's
    // mutants and the probe, which compare colors and need no layers (a Phong pass
    // each would double their cost).
    image::Frame renderUserColors(const scenes::Scene& scene, const UserProgram& program,
                                  bool fillUnusedLightSlots = false);

    // Builds the program (as renderUserProgram does on first use), so that its errors
    // come before any scene is rendered.
    void buildUserProgram(const UserProgram& program);

    // How many distinct programs this renderer has built (its cache's size), and how
    // many of them it loaded from the cache on disk instead of compiling them
    // (raster/program_cache.h).
    std::size_t programCount() const;
    std::size_t programsFromCache() const;

    // For mutation testing only (raster/mutation.h, `shadecheck mutate`): renders from
    // now on with the bug planted, or as normal again with null. Empties the program
    // cache either way, so no program outlives the mutation it was built with. The
    // mutation must outlive its use (the catalog's do). Throws std::logic_error, and
    // keeps the current mutation, when one of its edits does not apply.
    void setMutation(const Mutation* mutation);
    const Mutation* mutation() const { return activeMutation; }

    // What this renderer's frames come from (README, "Provenance"): the GL context's
    // gl.vendor, gl.renderer, gl.version (Mesa's version is in it) and gl.glsl_version;
    // and raster.threads, llvmpipe's LP_NUM_THREADS or "auto" (one per CPU). Makes the
    // context if needed. The same for every renderer: there is one context.
    static image::Provenance provenance();

    // The SHA-256 of the program render(scene, mode) compiles: its vertex stage's text
    // followed by its fragment stage's, as handed to glShaderSource (the embedded GLSL,
    // the specialisation's #defines and the planted mutation's edits).
    std::string shaderSha256(const scenes::Scene& scene, scenes::ShadingMode mode) const;

private:
    // Throws std::invalid_argument unless the frame is the scene's size.
    static void checkSize(const image::Frame& frame, const scenes::Scene& scene);
    // Context, program and targets (made if needed), upload and draw, finished.
    void draw(const scenes::Scene& scene, const ProgramKey& key, RasterTimings& timings);
    // Every render target into the frame's channels.
    void readBack(image::Frame& frame, RasterTimings& timings);
    // The frame's metadata: engine "raster", the shading (a mode's or a baseline's name),
    // the effects simulated, the scene.
    static void label(image::Frame& frame, const scenes::Scene& scene, std::string_view shading,
                      const std::string& effects);
    // The user's program drawn over the current targets and buffers; its color into R G
    // B, its depth's coverage into A.
    void drawUserPass(const scenes::Scene& scene, const UserProgram& program, bool fillUnusedLightSlots,
                      image::Frame& frame);

    struct Context;
    std::unique_ptr<Context> context;
    const Mutation* activeMutation = nullptr;  // null: the normal build's programs and uploads
};

}  // namespace shadecheck::raster
