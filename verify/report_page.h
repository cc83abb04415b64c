// verify's run as one self-contained HTML page (report/html_report.h): every case with
// its frames, and on request the accuracy sweep's plot and a light orbit's animation
// (`shadecheck report`, `verify --html`).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "compare/suite.h"
#include "image/output_set.h"
#include "report/html_report.h"
#include "scenes/parser.h"
#include "verify/progress.h"
#include "verify/scene_reading.h"
#include "verify/verifier.h"

namespace shadecheck::verify {

// Adds one of verify's cases with its frames: its page draws the model comparison
// (raster M against trace exact) and, when the frames carry it, trace exact with the
// effects left out of them. A case without frames (not run) gets its figures and gates
// only.
void addVerifiedCase(report::HtmlReport& page, const compare::SuiteCase& verified, const CaseFrames* frames);

// DIR/index.html, the page's file; its folder DIR is made if missing (its parent must
// exist): check it with outputs.check(reportPagePath(DIR), true) before the work.
std::filesystem::path reportPagePath(const std::filesystem::path& directory);

// Writes the page as reportPagePath(directory) through outputs; returns that path.
// Throws image::FileError.
std::filesystem::path writeReportPage(const report::HtmlReport& page, const std::filesystem::path& directory,
                                      image::OutputSet& outputs);

// The most orbit frames a page holds: a larger --orbit-light is capped, with a note.
// 120 frames, 15 s of the page's playback at 8 frames a second: the demo's four scenes
// take about 70 kB a frame together (1.7 MB for 24), so about 8.4 MB of orbit; 1000
// frames made a 500 MB page that took 35 s to open.
inline constexpr int maxReportOrbitFrames = 120;

struct ReportExtras {
    bool sweep = false;                    // tessellation 2, 4, 8, 16, 3 frames each
    std::optional<int> orbitFrames;        // light orbit frames, none without
    std::optional<int> orbitTessellation;  // the orbit's meshes no finer than this
    scenes::ParseOptions parse;            // how the scenes were read (the sweep and orbit read them again)
};

// Verifies each scene read in settings' modes, adding every case and the extras asked
// for to the page; returns the gated cases. A scene that could not be read is its
// notRunCases, on the page too, and the others still run. Notes (a scene with no light
// to orbit) go to notes.
compare::SuiteReport buildReport(report::HtmlReport& page, const std::vector<SceneInput>& inputs,
                                 const VerifySettings& settings, const ReportExtras& extras,
                                 std::vector<std::string>& notes, const StagedProgress& progress = {});

}  // namespace shadecheck::verify
