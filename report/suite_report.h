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

struct JunitOptions {
    // When set, each suite (a scene's path) is named relative to this folder, so that
    // runs from two checkouts name their tests alike; empty: suites as they are.
    std::filesystem::path root;
};

// A suite's name in JUnit: its path relative to root (directory symlinks resolved on
// both sides, as getcwd() does), '/'-separated; the suite itself when root is empty or
// no relative path exists.
std::string junitSuiteName(const std::string& suite, const std::filesystem::path& root);

// JUnit XML as CI servers read it (Jenkins, GitLab, GitHub test reporters; the mapping
// and what each shows: README, "JUnit in CI"): one <testsuite> per distinct SuiteCase::suite,
// one <testcase> per case (classname the suite's junitSuiteName, name the case, so a
// test keeps its name whatever its verdict), a <failure type="gate"> listing the
// breached gates of a failed case, an <error type="input"> with the message of a case
// not run; a warned case passes, its warnings first in its <system-out> and, for
// machines, a property shadecheck.warning.NAME of its suite; the suite's properties
// also hold the run's provenance record (shadecheck.provenance.KEY) and each case's
// (shadecheck.provenance.NAME.KEY). Times in seconds. Valid against tests/junit.xsd.
std::string toJunitXml(const compare::SuiteReport& report, const JunitOptions& options = {});

// Write atomically; throw image::ImageError naming the path when they cannot.
void writeSuiteJson(const compare::SuiteReport& report, const std::filesystem::path& path);
void writeJunit(const compare::SuiteReport& report, const std::filesystem::path& path,
                const JunitOptions& options = {});

}  // namespace shadecheck::report
