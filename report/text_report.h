// The human-readable report: idiff's lines, preceded by the error by cause.
#pragma once

#include <string>
#include <string_view>

#include "compare/result.h"

namespace shadecheck::report {

// Lines, in order:
//   Comparing "REFERENCE" and "TEST"
//   the compared channels (and those only in one frame, which were not compared);
//   when classes exist, the interior first (where a shading bug shows), its shading
//     terms, then edge, coverage and background, one line each;
//   idiff's block, in idiff's words and precision (figures as printf %g: 6 significant
//     digits, percentages 3, pixel values in their shortest exact float form), so that
//     a reader or a script used to idiff finds what it expects:
//       Mean error = 0.00625208
//       RMS error = 0.0322749
//       Peak SNR = 29.8227
//       Max error  = 0.2 @ (2, 2, B)  values are 0.5, 0.5, 0.5 vs 0.5, 0.5, 0.3
//       3 pixels (18.8%) over 1e-06      (warn threshold)
//       3 pixels (18.8%) over 1e-06      (fail threshold)
//     plus "99th percentile error = ..." after the max line, and the NaN/Inf count;
//   the detectors' regions (the first 10 of each; JSON has all);
//   the reasons of the verdict, then PASS, WARNING or FAILURE as idiff's last line.
// Unlike idiff, the figures are printed whatever the verdict (idiff hides them on PASS).
std::string formatText(const compare::Result& result, std::string_view referenceName,
                       std::string_view testName);

}  // namespace shadecheck::report
