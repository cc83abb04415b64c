// End-to-end tests of the `shadecheck` command: help, version, info, exit codes.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/temp_dir.h"

namespace {

using shadecheck::test_support::CommandResult;
using shadecheck::test_support::runCommand;
using shadecheck::test_support::TempDir;

const std::string binary = SHADECHECK_BINARY;
const std::string lectureScene = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/lecture/mytest3.scene";

CommandResult shadecheck(const std::string& arguments) { return runCommand(binary + " " + arguments); }

std::size_t lineCount(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

TEST(Cli, HelpListsInfoAndExitsZero) {
    CommandResult result = shadecheck("--help");
    EXPECT_EQ(result.exitCode, 0);
    EXPECT_NE(result.out.find("info"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("Exit codes"), std::string::npos) << result.out;
}

TEST(Cli, VersionPrintsTheProjectVersion) {
    CommandResult result = shadecheck("--version");
    EXPECT_EQ(result.exitCode, 0);
    EXPECT_EQ(result.out.rfind("shadecheck ", 0), 0u) << result.out;
    EXPECT_NE(result.out.find('.'), std::string::npos) << result.out;
}

TEST(Cli, NoSubcommandIsAnInputError) {
    EXPECT_EQ(shadecheck("").exitCode, 4);
    EXPECT_EQ(shadecheck("frobnicate").exitCode, 4);
}

TEST(Cli, InfoDescribesTheLectureScene) {
    CommandResult result = shadecheck("info " + lectureScene);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (const char* expected : {"hw2 (detected: 'light' at line", "640 x 480", "fovy 30 deg", "directional light",
                                 "point light", "teapot, 9216 triangles", "cube, 12 triangles",
                                 "attenuation off, shadows off, reflection off, spot lights off"}) {
        EXPECT_NE(result.out.find(expected), std::string::npos) << "missing '" << expected << "' in\n" << result.out;
    }
    EXPECT_TRUE(result.err.empty()) << result.err;
}

TEST(Cli, InfoJsonCarriesTheSameContent) {
    CommandResult result = shadecheck("info --json " + lectureScene);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    nlohmann::json info = nlohmann::json::parse(result.out);
    EXPECT_EQ(info["dialect"], "hw2");
    EXPECT_EQ(info["dialect_source"], "detected");
    EXPECT_EQ(info["size"], nlohmann::json::array({640, 480}));
    ASSERT_EQ(info["lights"].size(), 2u);
    EXPECT_EQ(info["lights"][0]["type"], "directional");
    EXPECT_EQ(info["lights"][1]["type"], "point");
    ASSERT_EQ(info["objects"].size(), 2u);
    EXPECT_EQ(info["objects"][1]["kind"], "teapot");
    EXPECT_EQ(info["objects"][1]["material"]["shininess"], 100.0);
    EXPECT_EQ(info["triangles"], 9216 + 12);
    EXPECT_EQ(info["effects"]["shadows"], false);
    EXPECT_EQ(info["tessellation"], 12);
    EXPECT_LT(info["camera"]["near"].get<double>(), info["camera"]["far"].get<double>());
}

TEST(Cli, TessellationAndSizeOptionsOverrideTheScene) {
    CommandResult result = shadecheck("info --json --tessellation 2 --size 64x32 " + lectureScene);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    nlohmann::json info = nlohmann::json::parse(result.out);
    EXPECT_EQ(info["objects"][1]["triangles"], 64 * 2 * 2);
    EXPECT_EQ(info["size"], nlohmann::json::array({64, 32}));
}

TEST(Cli, DialectOptionForcesTheDialect) {
    // The lecture scene is hw2; forcing hw3 makes its `light` lines a dialect conflict.
    CommandResult result = shadecheck("info --dialect hw3 " + lectureScene);
    EXPECT_EQ(result.exitCode, 4);
    EXPECT_NE(result.err.find("set by --dialect hw3"), std::string::npos) << result.err;
}

TEST(Cli, MalformedSceneIsOneLocatedLineAndExitFour) {
    TempDir dir("cli");
    auto scene = dir.write("bad.scene", "size 64 64\ncamera 0 0 5 0 0 0 0 1 0 45\npoint 1 2 3 1 1\n");
    CommandResult result = shadecheck("info " + scene);
    EXPECT_EQ(result.exitCode, 4);
    EXPECT_TRUE(result.out.empty()) << result.out;
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;
    EXPECT_EQ(result.err.rfind(scene + ":3:", 0), 0u) << result.err;
    EXPECT_NE(result.err.find("'point' takes 6 numbers (x y z r g b), got 5"), std::string::npos) << result.err;
}

// Inputs that cannot be shaded (issue 7): each is one located line and exit 4, never an
// image with NaN in it or an internal error. Both a line-by-line rule and one checked
// after the last line (the projection of a tiny fovy).
TEST(Cli, UnshadeableSceneIsOneLocatedLineAndExitFour) {
    TempDir dir("cli");
    const std::string header = "size 64 64\ncamera 0 0 5 0 0 0 0 1 0 45\n";
    const struct {
        std::string text;
        std::string location;  // ":line:col:"
        std::string message;
    } cases[] = {
        {header + "attenuation 1 -1 0\npoint 0 0 0 1 1 1\n", ":3:15:", "'attenuation' c1 is negative"},
        {header + "directional 0 0 0 1 1 1\n", ":3:13:", "'directional' direction is zero"},
        {"size 64 64\ncamera 0 0 5 0 0 0 0 0 1 45\n", ":2:20:", "parallel to the view direction"},
        {"size 64 64\ncamera 0 0 5 0 0 0 0 1 0 180\n", ":2:26:", "fovy must be between 0 and 180"},
        {"size 64 64\ncamera 0 0 5 0 0 0 0 1 0 1e-40\nsphere 0 0 0 1\n", ":2:26:", "projection overflows"},
        // These two parsed before; `render` then failed as an internal error (the normal
        // matrix of a transform that underflowed to singular) or aborted in Embree (a NaN
        // shadow ray towards a direction too short to normalize).
        {header + "scale 1e-25 1e-25 1e-25\nscale 1e-25 1 1\nsphere 0 0 0 1\n", ":3:7:", "nearly singular"},
        {header + "directional 1e-30 0 0 1 1 1\nsphere 0 0 0 1\n", ":3:13:", "too short to normalize"},
    };
    for (const auto& c : cases) {
        auto scene = dir.write("bad.scene", c.text);
        CommandResult result = shadecheck("info " + scene);
        EXPECT_EQ(result.exitCode, 4) << c.text << result.err;
        EXPECT_TRUE(result.out.empty()) << result.out;
        EXPECT_EQ(lineCount(result.err), 1u) << result.err;
        EXPECT_EQ(result.err.rfind(scene + c.location + " ", 0), 0u) << result.err;
        EXPECT_NE(result.err.find(c.message), std::string::npos) << result.err;
    }
}

TEST(Cli, MissingOrUnreadableSceneIsExitFour) {
    TempDir dir("cli");
    std::string missing = (dir.path / "nope.scene").string();
    CommandResult result = shadecheck("info " + missing);
    EXPECT_EQ(result.exitCode, 4);
    EXPECT_NE(result.err.find(missing), std::string::npos) << result.err;
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;

    CommandResult directory = shadecheck("info " + dir.path.string());
    EXPECT_EQ(directory.exitCode, 4);
    EXPECT_NE(directory.err.find("directory"), std::string::npos) << directory.err;
}

TEST(Cli, BadOptionValuesAreExitFour) {
    EXPECT_EQ(shadecheck("info --size 0x10 " + lectureScene).exitCode, 4);
    EXPECT_EQ(shadecheck("info --size 1000000x1000000 " + lectureScene).exitCode, 4);
    EXPECT_EQ(shadecheck("info --size abc " + lectureScene).exitCode, 4);
    EXPECT_EQ(shadecheck("info --tessellation 0 " + lectureScene).exitCode, 4);
    EXPECT_EQ(shadecheck("info --dialect hw4 " + lectureScene).exitCode, 4);
    EXPECT_EQ(shadecheck("info").exitCode, 4);
}

TEST(Cli, ErrorsWriteNothing) {
    // A failed parse must leave the folder as it was: no partial output of any kind.
    TempDir dir("cli");
    auto scene = dir.write("bad.scene", "size 64 64\noutput out.png\nfrobnicate\n");
    CommandResult result = runCommand("cd " + dir.path.string() + " && " + binary + " info bad.scene");
    EXPECT_EQ(result.exitCode, 4);
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path)) ++files;
    EXPECT_EQ(files, 1u);
}

}  // namespace

namespace {

const std::string quadScene = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/analytic/quad-directional.scene";

TEST(CliRender, WritesAnExrWithEveryLayerAndAPng) {
    TempDir dir("cli");
    for (const char* engine : {"raster", "trace"}) {
        std::string exr = (dir.path / (std::string(engine) + ".exr")).string();
        std::string png = (dir.path / (std::string(engine) + ".png")).string();
        CommandResult result = shadecheck("render " + quadScene + " --engine " + engine + " --shading phong --size 64x48 -o " +
                                          exr + " --png " + png + " --time");
        ASSERT_EQ(result.exitCode, 0) << result.err;
        EXPECT_NE(result.out.find(std::string(engine) + " phong 64x48"), std::string::npos) << result.out;
        EXPECT_TRUE(std::filesystem::is_regular_file(exr));
        EXPECT_TRUE(std::filesystem::is_regular_file(png));
    }
    // The two engines' Phong renders of a flat quad agree: compare exits 0 within 1e-4.
    CommandResult compared = shadecheck("compare " + (dir.path / "trace.exr").string() + " " +
                                        (dir.path / "raster.exr").string() + " --fail 1e-4 --warn 1e-4 --allowfailures 64");
    EXPECT_EQ(compared.exitCode, 0) << compared.out << compared.err;
}

TEST(CliRender, BadRequestsWriteNothingAndExitFour) {
    TempDir dir("cli");
    std::string exr = (dir.path / "out.exr").string();
    EXPECT_EQ(shadecheck("render " + quadScene + " --engine raster --shading exact -o " + exr).exitCode, 4);
    EXPECT_EQ(shadecheck("render " + quadScene + " --engine trace --effects shadows,glitter -o " + exr).exitCode, 4);
    EXPECT_EQ(shadecheck("render " + quadScene + " -o " + (dir.path / "out.ppm").string()).exitCode, 4);
    EXPECT_EQ(shadecheck("render " + quadScene).exitCode, 4);  // no -o and no `output` line
    auto bad = dir.write("bad.scene", "size 8 8\ncamera 0 0 5 0 0 0 0 1 0 45\nsphere 0 0 0\n");
    CommandResult parse = shadecheck("render " + bad + " -o " + exr);
    EXPECT_EQ(parse.exitCode, 4);
    EXPECT_EQ(parse.err.rfind(bad + ":3:", 0), 0u) << parse.err;
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path)) ++files;
    EXPECT_EQ(files, 1u);  // only bad.scene
}

// Without -o, render writes the scene's `output` as the course's programs do: a .png name
// is the PNG, another name an EXR of that name with .exr; info names it. -o takes a .png too.
TEST(CliRender, HonoursTheScenesOutputLine) {
    TempDir dir("cli");
    const std::string body = "size 32 24\ncamera 0 0 4 0 0 0 0 1 0 45\ndirectional 0 0 1 1 1 1\ndiffuse 0.5 0.5 0.5\n"
                             "sphere 0 0 0 1\n";
    const std::string png = (dir.path / "scene1.png").string();
    const std::string pngScene = dir.write("png.scene", body + "output " + png + "\n");
    CommandResult result = shadecheck("render " + pngScene);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("wrote " + png), std::string::npos) << result.out;
    std::ifstream written(png, std::ios::binary);
    char magic[4] = {};
    written.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG");

    const std::string ppmScene = dir.write("ppm.scene", body + "output " + (dir.path / "scene2.ppm").string() + "\n");
    ASSERT_EQ(shadecheck("render " + ppmScene + " --engine trace").exitCode, 0);
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.path / "scene2.exr"));
    EXPECT_FALSE(std::filesystem::exists(dir.path / "scene2.ppm"));

    EXPECT_NE(shadecheck("info " + pngScene).out.find("output       " + png), std::string::npos);
    EXPECT_EQ(nlohmann::json::parse(shadecheck("info " + pngScene + " --json").out)["output"], png);

    const std::string chosen = (dir.path / "chosen.png").string();
    ASSERT_EQ(shadecheck("render " + pngScene + " -o " + chosen).exitCode, 0);
    EXPECT_TRUE(std::filesystem::is_regular_file(chosen));
}

TEST(CliCompare, ExitCodesFollowTheVerdict) {
    TempDir dir("cli");
    std::string a = (dir.path / "a.exr").string();
    std::string b = (dir.path / "b.exr").string();
    std::string small = (dir.path / "small.exr").string();
    ASSERT_EQ(shadecheck("render " + quadScene + " --engine raster --shading gouraud --size 32x32 -o " + a).exitCode, 0);
    ASSERT_EQ(shadecheck("render " + quadScene + " --engine raster --shading flat --size 32x32 -o " + b).exitCode, 0);
    ASSERT_EQ(shadecheck("render " + quadScene + " --engine raster --size 16x16 -o " + small).exitCode, 0);
    EXPECT_EQ(shadecheck("compare " + a + " " + a).exitCode, 0);
    EXPECT_EQ(shadecheck("compare " + a + " " + b).exitCode, 2);  // flat's facets against Gouraud
    CommandResult sizes = shadecheck("compare " + a + " " + small);
    EXPECT_EQ(sizes.exitCode, 3);
    EXPECT_NE(sizes.err.find("32x32"), std::string::npos) << sizes.err;
    EXPECT_NE(sizes.err.find("16x16"), std::string::npos) << sizes.err;
    EXPECT_EQ(shadecheck("compare " + a + " " + (dir.path / "missing.exr").string()).exitCode, 4);
}

}  // namespace
