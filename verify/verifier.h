// One scene through both engines in each shading mode, compared and gated: the work of
// `verify` (DESIGN.md, "Data flow"), which report, mutate and the shader check build on.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "compare/detector.h"
#include "compare/finite_check.h"
#include "compare/gate.h"
#include "compare/suite.h"
#include "image/frame.h"
#include "raster/raster_renderer.h"
#include "raster/user_program.h"
#include "scenes/scene.h"

namespace shadecheck::verify {

class KnownBugTally;  // verify/shader_check.h

struct VerifySettings {
    std::vector<scenes::ShadingMode> modes{scenes::ShadingMode::flat, scenes::ShadingMode::gouraud,
                                           scenes::ShadingMode::phong};
    // The effects the traced images simulate, of those the scene calls for. Default:
    // what the rasterizer can show too, so that both sides compare like with like; the
    // others are measured apart, as comparison "effects".
    scenes::Effects tracedEffects = raster::RasterRenderer::renderedEffects();
    // Gates from the command line, for every mode (resolveComparison has given each
    // its comparison).
    std::vector<compare::Gate> gates;
    compare::DetectorOptions detectors;
    // The shader check (`verify --shader`): each scene's raster frame comes from this
    // user's program instead of ours, in the one mode phong (a case = scene x the
    // program), with its findings (verify/shader_check.h). Null: our own programs.
    const raster::UserProgram* shader = nullptr;
    // With shader: gets each scene's matching catalog bugs, for the diagnosis over the
    // run (verifyScenes fills its own when null). Not owned.
    KnownBugTally* knownBugs = nullptr;
    // Keep trace exact with every effect while the scene's cases run, for a report that
    // shows it beside them (CaseFrames::withEffects): one more frame held.
    bool keepEffectsFrame = false;
};

// Makes settings a shader check of program (which must outlive them): the one mode phong.
void checkUserProgram(VerifySettings& settings, const raster::UserProgram& program);

// The case name for a mode: the mode's word, or "shader" for the shader check.
std::string caseName(const VerifySettings& settings, scenes::ShadingMode mode);

// The frames of one case, for the reports that draw them: valid while a CaseSink runs,
// and dropped after it, so that a run holds no more than one case's frames.
struct CaseFrames {
    const image::Frame& raster;  // raster mode M
    const image::Frame& trace;   // trace mode M
    const image::Frame& exact;   // trace exact
    // Trace exact with every effect the scene calls for, when some were left out of the
    // frames above and the settings keep it (VerifySettings::keepEffectsFrame); else null.
    const image::Frame* withEffects = nullptr;
};
// Called with each case as soon as it is gated, and its frames.
using CaseSink = std::function<void(const compare::SuiteCase&, const CaseFrames&)>;

// What the tracer renders for one scene: the references each raster render is compared
// with. They do not depend on the rasterizer, so a caller that rasterizes one scene many
// times (mutation testing) traces it once.
struct TracedFrame {
    image::Frame frame;
    double ms = 0.0;
    // compare::findNonFinite(frame), found on the thread that traced it, once.
    std::optional<compare::NonFiniteChannels> nonFinite;
};
// The effects the traced images leave out, measured once per scene (it does not depend
// on the mode): trace exact with every effect against trace exact as compared. The
// frame with every effect is kept only when the settings ask (keepEffectsFrame).
struct LeftOutEffects {
    double traceMs = 0.0;
    double compareMs = 0.0;
    compare::Result result;
    std::optional<compare::NonFiniteChannels> nonFinite;  // of the frame with every effect
    std::optional<image::Frame> frame;
};
struct SceneReferences {
    scenes::Effects traced;  // the effects simulated in every frame below
    TracedFrame exact;
    std::optional<LeftOutEffects> effects;  // when the scene calls for effects left out
    std::vector<std::pair<scenes::ShadingMode, TracedFrame>> byMode;  // in settings.modes order
};
SceneReferences traceReferences(const scenes::Scene& scene, const VerifySettings& settings);

// Frees the per-pixel classes of each of the case's comparisons (Result::pixelClasses)
// once its pictures are drawn: of a batch's cases only their figures are kept.
void dropPixelClasses(compare::SuiteCase& verified);

class Verifier {
public:
    // One case per mode, in the order of settings.modes. Each case carries the
    // comparisons "implementation" (reference trace M, test raster M), "model"
    // (reference trace exact, test raster M) and, when the scene calls for effects
    // that were left out, "effects" (reference trace exact with every effect, test
    // trace exact as compared); its gates are, in order: the implementation budget
    // (shading/precision_budget.h) on interior.max, a check that no rendered frame
    // holds NaN or Inf in any layer, the scene's expect lines, settings.gates.
    // Each mode's trace is rendered when its case runs, on a second thread while the
    // raster frame renders, and dropped after the case (and sink, when given, has seen
    // the case's frames): at most three frames are held at once.
    std::vector<compare::SuiteCase> verify(const scenes::Scene& scene, const VerifySettings& settings,
                                           const CaseSink& sink = {});

    // As above, against references traced earlier with the same settings.
    std::vector<compare::SuiteCase> verify(const scenes::Scene& scene, const SceneReferences& references,
                                           const VerifySettings& settings, const CaseSink& sink = {});

    // One mode's case, against references that hold that mode (references.byMode[modeIndex]).
    compare::SuiteCase verifyMode(const scenes::Scene& scene, const SceneReferences& references,
                                  std::size_t modeIndex, const VerifySettings& settings, const CaseSink& sink = {});

    // The rasterizer every case renders with, for callers that configure it.
    raster::RasterRenderer& rasterizer() { return raster; }

private:
    struct RasterFrame {
        image::Frame frame;
        double ms = 0.0;
    };
    // The case's raster frame: our program in mode, or the settings' user program.
    RasterFrame rasterize(const scenes::Scene& scene, scenes::ShadingMode mode, const VerifySettings& settings);

    // The case of mode: its raster frame against its trace; firstOfScene: the case the
    // scene's one-off renders and comparisons are charged to.
    compare::SuiteCase verifyCase(const scenes::Scene& scene, const SceneReferences& references,
                                  scenes::ShadingMode mode, const TracedFrame& trace, RasterFrame rastered,
                                  bool firstOfScene, const VerifySettings& settings, const CaseSink& sink);

    raster::RasterRenderer raster;
};

}  // namespace shadecheck::verify
