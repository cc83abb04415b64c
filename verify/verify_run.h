// `verify` over many scenes: every case gated, and the pictures asked for drawn per case
// (heat map, diff EXR) or gathered on one HTML page.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "compare/suite.h"
#include "image/output_set.h"
#include "report/heatmap.h"
#include "report/html_report.h"
#include "scenes/scene.h"
#include "verify/scene_reading.h"
#include "verify/verifier.h"

namespace shadecheck::verify {

struct CaseDrawings {
    std::string heatmap;  // PNG of each case's model error; empty: none
    std::string diff;     // EXR of each case's model error; empty: none
    report::HtmlReport* page = nullptr;  // every case with its frames; null: none
    report::HeatmapOptions heatmapOptions;
};

// `path` itself when the run has one case; else path's stem, ".SCENE.MODE" and its
// extension, SCENE the scene file's stem (or its whole path, '/' as '-', when two
// scenes of the run share a stem).
std::string caseOutputPath(const std::filesystem::path& path, const std::string& scene, const std::string& mode,
                           const std::vector<std::string>& allScenes, std::size_t caseCount);

// The cases that stand for a scene not run: one that could not be read, or one the
// shader check's interface cannot express (raster::interfaceRefusal, as their error);
// empty when the scene runs.
std::vector<compare::SuiteCase> casesNotRun(const SceneInput& input, const VerifySettings& settings);

// Verifies each scene read in each of settings' modes, drawing what drawings asks for
// as each scene is done (so only one scene's frames are held); the heat maps and diffs
// are written through outputs. A scene that could not be read is its notRunCases, and
// the others still run.
compare::SuiteReport verifyScenes(const std::vector<SceneInput>& inputs, const VerifySettings& settings,
                                  const CaseDrawings& drawings, image::OutputSet& outputs);

}  // namespace shadecheck::verify
