// The gates of a verify case: the implementation budget, finite frames, the scene's
// `expect` lines and the command line's, each resolved to the comparison it reads.
#pragma once

#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "compare/finite_check.h"
#include "compare/gate.h"
#include "image/frame.h"
#include "scenes/scene.h"

namespace shadecheck::verify {

// The comparisons of a case a gate may name by prefixing its metric: implementation
// (raster M against trace M), model (raster M against trace exact) and effects (trace
// exact without the effects the rasterizer cannot show against trace exact with them).
std::span<const std::string_view> comparisonNames();

// A gate without a comparison reads the model comparison when it names a detector
// metric (artifacts exist only against the true surface), the implementation one
// otherwise.
compare::Gate resolveComparison(compare::Gate gate);

// A `--gate` / `--warn-gate` text, resolved. Throws compare::GateError for bad text
// or a comparison verify does not have.
compare::Gate parseCommandLineGate(std::string_view text, compare::Verdict onBreach, const std::string& origin);

// The scene's expect lines for one mode, read with compare's gate grammar and located at
// their lines. Throws scenes::SceneError at the word that is wrong (file:line:col).
std::vector<compare::Gate> expectedGates(const scenes::Scene& scene, scenes::ShadingMode mode);

// interior.excess of the implementation comparison (the error beyond the local slope,
// compare/gradient_excess.h) within shading/precision_budget.h's budget for the scene's
// shininess and lighting scale; a warning when interior is empty.
compare::Gate budgetGate(const scenes::Scene& scene);

// The same budget on seam.excess: where the mesh's shading is continuous across an
// edge, the engines' two sides agree to the slope plus the budget; where it is not (face
// normals, flat), the step itself allows the difference. No seam pixel: nothing to judge.
compare::Gate seamGate(const scenes::Scene& scene);

// A rendered frame with a NaN or an infinity in any layer is broken, whatever the
// comparisons make of it (they only look at the compared channels). Null frames are
// skipped.
compare::GateOutcome finiteFramesOutcome(std::initializer_list<std::pair<const char*, const image::Frame*>> frames);
// The same from each frame's compare::findNonFinite, for a frame no longer held.
using NonFiniteFinding = std::pair<std::string, std::optional<compare::NonFiniteChannels>>;
compare::GateOutcome finiteFramesOutcome(const std::vector<NonFiniteFinding>& findings);

}  // namespace shadecheck::verify
