// The scene language's gate names (scenes/expect.cpp) are exactly those compare/ can
// measure (compare/metrics.cpp): an `expect` line that parses always has a value.
#include <algorithm>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "scenes/expect.h"

namespace {

std::set<std::string> asSet(std::span<const std::string_view> names) {
    std::set<std::string> set;
    for (std::string_view name : names) set.emplace(name);
    return set;
}

TEST(GateVocabulary, SceneLanguageAndCompareAgree) {
    std::set<std::string> language = asSet(shadecheck::scenes::gateMetricNames());
    std::set<std::string> measured = asSet(shadecheck::compare::metricNames());
    EXPECT_EQ(language, measured);
    EXPECT_EQ(language.size(), shadecheck::scenes::gateMetricNames().size()) << "duplicate names in the language";
    for (const std::string& name : language) EXPECT_TRUE(shadecheck::compare::isMetricName(name)) << name;
}

}  // namespace
