// `shadecheck report`: verify's run as one self-contained HTML page (verify/report_page.h),
// with the accuracy sweep's plot and a light orbit's animation on request.
#pragma once

#include <CLI/CLI.hpp>

namespace shadecheck::cli {

void addReportCommand(CLI::App& app, int& exitCode);

}  // namespace shadecheck::cli
