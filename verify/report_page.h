// verify's run as one self-contained HTML page (report/html_report.h): every case with
// its frames, and on request the accuracy sweep's plot and a light orbit's animation
// (`shadecheck report`, `verify --html`).
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "compare/suite.h"
#include "report/html_report.h"
#include "scenes/parser.h"
#include "verify/progress.h"
#include "verify/verifier.h"

namespace shadecheck::verify {

// Adds verify's cases of one scene with their frames: each case's page draws its model
// comparison (raster M against trace exact). frames[i] belongs to cases[i].
void addVerifiedCases(report::HtmlReport& page, std::span<const compare::SuiteCase> cases,
                      std::span<const CaseFrames> frames);

// Writes the page as DIR/index.html, making DIR if needed; returns that path. Throws
// image::FileError.
std::filesystem::path writeReportPage(const report::HtmlReport& page, const std::filesystem::path& directory);

struct ReportExtras {
    bool sweep = false;                    // tessellation 2, 4, 8, 16, 3 frames each
    std::optional<int> orbitFrames;        // light orbit frames, none without
    std::optional<int> orbitTessellation;  // the orbit's meshes no finer than this
    scenes::ParseOptions parse;            // how the scenes were read (the sweep and orbit read them again)
};

// Verifies scenes[i] (read from paths[i]) in settings' modes, adding every case and the
// extras asked for to the page; returns the gated cases. Notes (a scene with no light to
// orbit) go to notes.
compare::SuiteReport buildReport(report::HtmlReport& page, const std::vector<scenes::Scene>& scenes,
                                 const std::vector<std::string>& paths, const VerifySettings& settings,
                                 const ReportExtras& extras, std::vector<std::string>& notes,
                                 const StagedProgress& progress = {});

}  // namespace shadecheck::verify
