// End-to-end tests of every output path of every command (issue 14, item 3): one that
// cannot be written stops the command before any work, with one line naming it, and
// none of the command's other outputs is left behind.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using shadecheck::test_support::CommandResult;
using shadecheck::test_support::readWholeFile;
using shadecheck::test_support::childrenCpuSeconds;
using shadecheck::test_support::runCommand;
using shadecheck::test_support::TempDir;

const std::string binary = SHADECHECK_BINARY;
const std::string catalog = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/";
const std::string missedHighlight = catalog + "artifacts/missed-highlight.scene";
const std::string quad = catalog + "analytic/quad-directional.scene";

// A command line with its output options, each written "--option @name": @name is a
// file or folder in the test's output folder, or the unwritable path under test.
struct Command {
    std::string arguments;
    std::vector<std::pair<std::string, std::string>> outputs;  // option, file name
};

// Done in full, each of these costs 2 to 4 s of CPU here; refused, a few hundredths. A
// refusal must cost under a second of CPU, and print nothing on stdout: nothing ran.
constexpr double refusalCpuSeconds = 1.0;


std::vector<Command> commands(const std::string& a, const std::string& b) {
    return {
        {"render " + missedHighlight + " --size 2048x2048 --engine trace --shading exact",
         {{"-o", "r.exr"}, {"--png", "r.png"}}},
        {"compare " + a + " " + b, {{"--json", "c.json"}, {"--heatmap", "h.png"}, {"--diff", "d.exr"}}},
        {"verify " + missedHighlight + " --size 1024x1024",
         {{"--json", "v.json"}, {"--junit", "v.xml"}, {"--heatmap", "h.png"}, {"--diff", "d.exr"}, {"--html", "html"}}},
        {"report " + missedHighlight + " --size 1024x1024", {{"-o", "report"}}},
        {"mutate " + quad + " --size 64x64", {{"--json", "m.json"}}},
        {"sweep " + missedHighlight + " --tessellation 2,4,8 --repeat 3",
         {{"--csv", "s.csv"}, {"--json", "s.json"}, {"--plot", "s.svg"}}},
    };
}

std::size_t entries(const fs::path& folder) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : fs::recursive_directory_iterator(folder)) ++n;
    return n;
}

TEST(OutputPaths, AnUnwritableOutputStopsEveryCommandFirstAndLeavesNothing) {
    TempDir dir("output-paths");
    const fs::path out = dir.path / "out";
    const std::string a = dir.file("a.exr"), b = dir.file("b.exr");
    // 1024x1024 frames: comparing them in full takes 2 s.
    for (const auto& [file, mode] : {std::pair{a, "gouraud"}, std::pair{b, "phong"}}) {
        ASSERT_EQ(runCommand(binary + " render " + missedHighlight + " --size 1024x1024 --shading " + mode + " -o " +
                             file).exitCode,
                  0);
    }
    const std::string notAFolder = dir.write("plain-file", "x");
    // Unwritable: a folder that does not exist, and a file where a folder should be.
    const std::vector<std::pair<std::string, std::string>> unwritable{
        {dir.file("missing"), "does not exist"}, {notAFolder, "is not a directory"}};

    for (const Command& command : commands(a, b)) {
        for (std::size_t bad = 0; bad < command.outputs.size(); ++bad) {
            for (const auto& [folder, reason] : unwritable) {
                fs::remove_all(out);
                fs::create_directory(out);
                std::string line = binary + " " + command.arguments;
                std::string badPath;
                for (std::size_t i = 0; i < command.outputs.size(); ++i) {
                    const auto& [option, name] = command.outputs[i];
                    const std::string path = (i == bad ? fs::path(folder) : out) / name;
                    if (i == bad) badPath = path;
                    line += " " + option + " " + path;
                }
                const double cpuBefore = childrenCpuSeconds();
                CommandResult r = runCommand(line);
                EXPECT_EQ(r.exitCode, 4) << line << "\n" << r.out << r.err;
                EXPECT_LT(childrenCpuSeconds() - cpuBefore, refusalCpuSeconds) << line;
                EXPECT_EQ(r.out, "") << line;
                EXPECT_EQ(r.err.rfind(badPath, 0), 0u) << line << "\n" << r.err;
                EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
                EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
                EXPECT_EQ(entries(out), 0u) << "outputs left behind by " << line;
            }
        }
    }
    EXPECT_FALSE(fs::exists(dir.file("missing"))) << "no folder made on the way";
}

// A command that stops leaves the files it would have replaced as they were.
TEST(OutputPaths, AStoppedCommandKeepsTheOldFiles) {
    TempDir dir("output-paths-old");
    const std::string a = dir.file("a.exr"), b = dir.file("b.exr");
    ASSERT_EQ(runCommand(binary + " render " + quad + " --size 32x32 --shading flat -o " + a).exitCode, 0);
    ASSERT_EQ(runCommand(binary + " render " + quad + " --size 16x16 -o " + b).exitCode, 0);
    const std::string old = dir.write("c.json", "old");
    CommandResult unwritable = runCommand(binary + " compare " + a + " " + a + " --json " + old + " --heatmap " +
                                          dir.file("missing/h.png"));
    EXPECT_EQ(unwritable.exitCode, 4) << unwritable.err;
    EXPECT_EQ(readWholeFile(old), "old");
    // Not comparable (exit 3) is decided after the checks: still nothing written.
    CommandResult sizes = runCommand(binary + " compare " + a + " " + b + " --json " + old + " --heatmap " +
                                     dir.file("h.png"));
    EXPECT_EQ(sizes.exitCode, 3) << sizes.err;
    EXPECT_EQ(readWholeFile(old), "old");
    EXPECT_FALSE(fs::exists(dir.file("h.png")));
    // Two outputs naming one file: refused, as the second would replace the first.
    CommandResult twice = runCommand(binary + " compare " + a + " " + a + " --json " + old + " --heatmap " + old);
    EXPECT_EQ(twice.exitCode, 4);
    EXPECT_NE(twice.err.find("named for two outputs"), std::string::npos) << twice.err;
    EXPECT_EQ(readWholeFile(old), "old");
}

}  // namespace
