// The reports of a gated run (suite.h): text summary, JSON and JUnit XML.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "compare/suite.h"

namespace shadecheck::report {

// Schema "shadecheck.verify" (report/json_schema.md, second part): versioned like
// shadecheck.compare, whose objects it embeds for each comparison.
inline constexpr std::string_view suiteSchemaName = "shadecheck.verify";
inline constexpr int suiteSchemaVersion = 1;

// For each case: a header line with its verdict, one line per comparison leading with
// the interior error (where a shading bug shows), the artifact counts, the gates (each
// breached one marked FAIL or WARN), notes and timings, or for a case not run its error;
// then a closing line with the run's verdict and the counts of passed, warned and failed
// cases (and of those not run, when there are any).
std::string formatSuiteText(const compare::SuiteReport& report);

nlohmann::json toJson(const compare::SuiteReport& report);

// JUnit XML as CI servers read it (Jenkins, GitLab, GitHub test reporters): one
// <testsuite> per distinct SuiteCase::suite, one <testcase> per case (classname the
// suite, name the case), a <failure> per case whose verdict is fail listing the breached
// gates, an <error type="input"> with the message of a case not run, warnings in
// <system-out>; times in seconds.
std::string toJunitXml(const compare::SuiteReport& report);

// Write atomically; throw image::ImageError naming the path when they cannot.
void writeSuiteJson(const compare::SuiteReport& report, const std::filesystem::path& path);
void writeJunit(const compare::SuiteReport& report, const std::filesystem::path& path);

}  // namespace shadecheck::report
