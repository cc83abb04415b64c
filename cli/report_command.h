// `shadecheck report`: verify's run as one self-contained HTML page (compare/html_report.h),
// with the accuracy sweep's plot and a light orbit's animation on request; and the
// pieces `verify --html` shares with it.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/verify.h"
#include "compare/html_report.h"

namespace shadecheck::cli {

void addReportCommand(CLI::App& app, int& exitCode);

// Adds verify's cases of one scene with their frames: each case's page draws its model
// comparison (raster M against trace exact). frames[i] belongs to cases[i].
void addVerifiedCases(compare::HtmlReport& page, std::span<const compare::SuiteCase> cases,
                      std::span<const CaseFrames> frames);

// Writes the page as DIR/index.html, making DIR if needed; returns that path.
std::filesystem::path writeReportPage(const compare::HtmlReport& page, const std::filesystem::path& directory);

}  // namespace shadecheck::cli
