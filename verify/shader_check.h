// The shader check (`verify --shader`): what verify adds to a case whose raster frame
// came from a user's program: the interface's findings, the differential probe, and the
// diagnosis that says which term the error follows.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "compare/suite.h"
#include "image/frame.h"
#include "raster/raster_renderer.h"
#include "raster/user_program.h"
#include "scenes/scene.h"

namespace shadecheck::verify {

// The least-squares fit of the user's error (user - trace Phong, per channel, on the
// pixels both frames cover on the same object) against the formula's terms: the
// material's ambient and emission (constant per object) and the tracer's diffuse and
// specular layers. error ~ a ambient + m emission + d diffuse + s specular.
struct TermFit {
    double ambient = 0.0;
    double emission = 0.0;
    double diffuse = 0.0;
    double specular = 0.0;
    bool ambientWithEmission = false;  // the two were collinear here: `ambient` is their sum's factor
    double explained = 0.0;            // 1 - residual / error, squared sums
    double errorRms = 0.0;
    double lobeShare = 0.0;            // share of the squared error where the specular term is lit
    std::size_t samples = 0;           // pixel channels fitted
};
TermFit fitTerms(const scenes::Scene& scene, const image::Frame& user, const image::Frame& tracePhong);

// The fit in words, one line ("emission is missing: the error equals -1.00 x emission
// on every covered pixel"), or "" when there is no error worth a word.
std::string describeFit(const TermFit& fit);

// The catalog's student bugs whose frames equal the user's, scene by scene over a run:
// the diagnosis names a bug with the share of scenes it explains ("behaves exactly like
// emission-missing on 3 of 3 scenes"), which one scene alone cannot tell (a bug that
// does not show there behaves like a correct shader).
class KnownBugTally {
public:
    // One scene's matches (catalog names), and whether its case failed.
    void add(const std::vector<std::string>& matched, bool failed);
    // "diagnosis over the N scenes: behaves exactly like emission-missing (...) on 3 of
    // 3 scenes; ..." for each bug that matched on a failing scene, most scenes first; ""
    // when no scene failed or none matched where one did.
    std::string summary(raster::ShaderInterface shaderInterface) const;

private:
    std::size_t scenes = 0;
    std::vector<std::pair<std::string, std::size_t>> counts;  // name -> scenes matched, in first-seen order
    std::vector<std::string> explainFailure;  // names that matched on some failing scene
};

// What the shader check adds to case c (its gates already applied): the interface
// choice as a note, a warning per declared uniform the interface lacks, the hw2
// probe's outcome (slots past numused filled: warn when the image changes but the case
// otherwise passes, fail when it also fails or the probe makes NaN), and, when the case
// does not pass, the diagnosis as notes: coverage or the term fit, and the catalog's
// student bugs (raster/user_mutants.h) whose frames equal the user's within the budget.
// A warning per local the program reads before writing (undefined in GLSL). tally, when
// given, gets this scene's matching bugs whether the case fails or not.
void addShaderFindings(compare::SuiteCase& c, const scenes::Scene& scene, const raster::UserProgram& program,
                       raster::RasterRenderer& raster, const image::Frame& user, const image::Frame& tracePhong,
                       KnownBugTally* tally = nullptr);

}  // namespace shadecheck::verify
