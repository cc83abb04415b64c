// End-to-end tests of the memory budget (issue 14, item 2): a command whose estimate
// exceeds --memory-limit refuses before any work, in under a second, with exit 4, one
// line giving the estimate and the largest size that fits, and no output.
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "image/frame.h"
#include "image/png_io.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using shadecheck::test_support::CommandResult;
using shadecheck::test_support::childrenCpuSeconds;
using shadecheck::test_support::runCommand;
using shadecheck::test_support::TempDir;

const std::string binary = SHADECHECK_BINARY;
const std::string catalog = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/";
const std::string missedHighlight = catalog + "artifacts/missed-highlight.scene";

// Done in full at 16384x2048, verify takes minutes and about 15 GB; refused, it costs
// what parsing the scene costs (hundredths of a second of CPU).
constexpr double refusalCpuSeconds = 1.0;

struct Timed {
    CommandResult result;
    double cpuSeconds = 0.0;  // the command's (childrenCpuSeconds)
};

Timed timedRun(const std::string& arguments) {
    const double before = childrenCpuSeconds();
    CommandResult result = runCommand(binary + " " + arguments);
    return {result, childrenCpuSeconds() - before};
}

// "... the largest size that fits is WxH (--size)" -> "WxH".
std::string suggestedSize(const std::string& line) {
    std::smatch match;
    const std::regex fits("the largest size that fits is ([0-9]+x[0-9]+)");
    return std::regex_search(line, match, fits) ? match[1].str() : "";
}

TEST(MemoryCli, EveryCommandRefusesAHugeSizeInUnderASecondOfCpuWithOneLineAndNoOutput) {
    TempDir dir("memory-cli");
    const std::string size = " --size 16384x2048 --memory-limit 1G";
    const std::vector<std::pair<std::string, std::string>> commands = {
        {"verify " + missedHighlight + size + " --json " + dir.file("v.json") + " --heatmap " + dir.file("h.png"),
         "verify"},
        {"render " + missedHighlight + size + " -o " + dir.file("r.exr") + " --png " + dir.file("r.png"), "render"},
        {"report " + missedHighlight + size + " -o " + dir.file("page"), "report"},
        {"mutate " + missedHighlight + size + " --json " + dir.file("m.json"), "mutate"},
        {"sweep " + missedHighlight + size + " --tessellation 2,4 --csv " + dir.file("s.csv"), "sweep"},
    };
    for (const auto& [arguments, command] : commands) {
        const Timed run = timedRun(arguments);
        EXPECT_EQ(run.result.exitCode, 4) << arguments << "\n" << run.result.err;
        EXPECT_LT(run.cpuSeconds, refusalCpuSeconds) << arguments;
        EXPECT_EQ(run.result.out, "") << arguments;
        const std::string& err = run.result.err;
        ASSERT_FALSE(err.empty()) << arguments;
        EXPECT_EQ(err.find('\n'), err.size() - 1) << "more than one line: " << err;
        EXPECT_EQ(err.rfind(missedHighlight + ": " + command + " needs about ", 0), 0u) << err;
        EXPECT_NE(err.find("at 16384x2048"), std::string::npos) << err;
        EXPECT_NE(err.find("more than the 1.0 GB of --memory-limit 1G"), std::string::npos) << err;
        EXPECT_NE(suggestedSize(err), "") << err;
    }
    EXPECT_TRUE(fs::is_empty(dir.path)) << "a refused command left output";
}

TEST(MemoryCli, CompareRefusesImagesThatDoNotFitBeforeReadingThem) {
    TempDir dir("memory-cli-compare");
    const std::string png = dir.file("big.png");
    shadecheck::image::Frame grey(4096, 2048);
    for (const char* c : {"R", "G", "B"}) grey.addChannel(c, 0.5f);
    shadecheck::image::writePng(grey, png);
    const std::string json = dir.file("c.json");
    // 8M pixels at about 100 B each do not fit in the 44 MB the process leaves of 300M.
    const Timed refused = timedRun("compare " + png + " " + png + " --memory-limit 300M --json " + json);
    EXPECT_EQ(refused.result.exitCode, 4) << refused.result.err;
    EXPECT_LT(refused.cpuSeconds, refusalCpuSeconds);
    EXPECT_EQ(refused.result.err.rfind(png + " vs " + png + ": compare needs about ", 0), 0u) << refused.result.err;
    EXPECT_EQ(refused.result.err.find('\n'), refused.result.err.size() - 1) << refused.result.err;
    EXPECT_FALSE(fs::exists(json));
    const Timed compared = timedRun("compare " + png + " " + png + " --memory-limit 4G --json " + json);
    EXPECT_EQ(compared.result.exitCode, 0) << compared.result.err;
    EXPECT_TRUE(fs::exists(json));
}

TEST(MemoryCli, TheSizeItSuggestsIsAccepted) {
    // A small limit, so that the suggested size renders in a moment.
    const std::string limit = " --memory-limit 300M";
    const Timed refused = timedRun("verify " + missedHighlight + " --size 16384x2048 --modes phong" + limit);
    ASSERT_EQ(refused.result.exitCode, 4) << refused.result.err;
    const std::string fits = suggestedSize(refused.result.err);
    ASSERT_NE(fits, "") << refused.result.err;
    const Timed accepted = timedRun("verify " + missedHighlight + " --size " + fits + " --modes phong" + limit);
    EXPECT_NE(accepted.result.exitCode, 4) << fits << ": " << accepted.result.err;
    EXPECT_EQ(accepted.result.err.find("needs about"), std::string::npos) << accepted.result.err;
}

TEST(MemoryCli, ASizeThatFitsRunsAndAMalformedLimitIsAnInputError) {
    const Timed small = timedRun("verify " + missedHighlight + " --size 64x48 --memory-limit 4G --modes phong");
    EXPECT_NE(small.result.exitCode, 4) << small.result.err;
    for (const char* bad : {"4Q", "-1G", "G", "0"}) {
        const Timed run = timedRun("verify " + missedHighlight + " --memory-limit " + bad);
        EXPECT_EQ(run.result.exitCode, 4) << bad;
        EXPECT_NE(run.result.err.find("--memory-limit"), std::string::npos) << run.result.err;
    }
}

}  // namespace
