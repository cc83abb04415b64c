// Tests of raster/mutation.h and `shadecheck mutate`: the catalog's edits apply to the
// files as they are, a stale edit fails loudly, the unmutated programs and frames are
// the normal build's, every mutant compiles, links and renders, and the command prints
// its kill matrix and exits as documented.
#include "raster/mutation.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "raster/raster_renderer.h"
#include "raster/shader_source.h"
#include "scenes/parser.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace {

namespace raster = shadecheck::raster;
namespace scenes = shadecheck::scenes;
using shadecheck::image::Frame;
using shadecheck::test_support::readWholeFile;
using shadecheck::test_support::runCommand;
using shadecheck::test_support::TempDir;

const std::filesystem::path kSource = SHADECHECK_SOURCE_DIR;
const std::string kBinary = SHADECHECK_BINARY;

scenes::Scene parse(const std::string& text) { return scenes::parseSceneText(text, "test.scene", kSource); }

raster::RasterRenderer& renderer() {
    static raster::RasterRenderer instance;  // the GL context is process-wide anyway
    return instance;
}

// Every kind of light, attenuation and a non-uniformly scaled sphere over a tilted quad:
// every branch of the lighting code is compiled in (the specialisation with all three
// light blocks), and the mesh has distinct vertex normals for the upload switches.
const char* kEveryLightScene = R"(size 48 36
camera 0 -3 2  0 0 0  0 0 1  45
maxdepth 1
shadows off
attenuation 1 0.2 0.1
directional 0.3 -0.5 1   0.6 0.6 0.6
point 1 -1 2   0.8 0.8 0.8
spot 0 0 3  0 0 -1  30 4   0.7 0.7 0.7
ambient 0.05 0.05 0.05
diffuse 0.5 0.5 0.5
specular 0.4 0.4 0.4
shininess 20
vertex -2 -2 0
vertex +2 -2 0
vertex +2 +2 0
vertex -2 +2 0
tri 0 1 2
tri 0 2 3
tessellation 4
pushTransform
translate 0 0 0.6
scale 1 0.8 0.5
sphere 0 0 0 1
popTransform
)";

// One directional light and no attenuation: the smallest specialisation.
const char* kOneLightScene = R"(size 32 32
camera 0 0 4  0 0 0  0 1 0  40
maxdepth 1
directional 0 0.5 1   1 1 1
diffuse 0.6 0.4 0.3
specular 0.3 0.3 0.3
shininess 10
tessellation 3
sphere 0 0 0 1
)";

std::vector<raster::ProgramKey> surfaceKeys() {
    std::vector<raster::ProgramKey> keys;
    for (raster::ProgramKind kind : {raster::ProgramKind::flat, raster::ProgramKind::gouraud, raster::ProgramKind::phong}) {
        raster::ProgramKey all;
        all.kind = kind;
        all.directionalLights = 1;
        all.pointLights = 2;
        all.spotLights = 1;
        all.attenuation = true;
        raster::ProgramKey one;
        one.kind = kind;
        one.directionalLights = 1;
        keys.push_back(all);
        keys.push_back(one);
    }
    return keys;
}

bool bitIdentical(const Frame& a, const Frame& b, std::string& where) {
    if (a.channelNames() != b.channelNames() || a.width() != b.width() || a.height() != b.height()) {
        where = "the frames' shapes differ";
        return false;
    }
    for (const std::string& name : a.channelNames()) {
        const auto x = a.channel(name);
        const auto y = b.channel(name);
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (std::bit_cast<std::uint32_t>(x[i]) != std::bit_cast<std::uint32_t>(y[i])) {
                where = name + " at pixel " + std::to_string(i);
                return false;
            }
        }
    }
    return true;
}

// "" when every value of every layer is finite, else the first channel that is not
// and how many of its values are not.
std::string nonFinite(const Frame& frame) {
    for (const std::string& name : frame.channelNames()) {
        std::size_t n = 0;
        for (float v : frame.channel(name)) n += !std::isfinite(v);
        if (n > 0) return name + ": " + std::to_string(n) + " values";
    }
    return "";
}

// ---------------------------------------------------------------------------------
// The catalog.

TEST(MutationCatalog, HasAtLeastFifteenNamedDescribedMutants) {
    const auto mutants = raster::shadingMutants();
    EXPECT_GE(mutants.size(), 15u);
    std::set<std::string> names;
    for (const raster::Mutation& m : mutants) {
        EXPECT_TRUE(names.insert(m.name).second) << "two mutants named " << m.name;
        EXPECT_FALSE(m.description.empty()) << m.name;
        EXPECT_EQ(m.name.find_first_of(" ,"), std::string::npos) << "a name for --mutants: " << m.name;
        EXPECT_TRUE(!m.edits.empty() || m.firstProvokingVertex || m.rotateTriangleNormals || m.lightsInWorldSpace)
            << m.name << " changes nothing";
        EXPECT_EQ(raster::findMutant(m.name), &m);
    }
    EXPECT_EQ(raster::findMutant("no-such-mutant"), nullptr);
}

// Each find text occurs in the file in the tree (the embedded text is that file), and
// every mutant's edits apply in order to what the surface programs embed.
TEST(MutationCatalog, EveryEditAppliesToTheFilesAsTheyAre) {
    for (const raster::Mutation& m : raster::shadingMutants()) {
        for (const raster::SourceEdit& edit : m.edits) {
            const std::string file = readWholeFile(kSource / edit.file);
            ASSERT_FALSE(file.empty()) << m.name << ": cannot read " << edit.file;
            EXPECT_NE(file.find(edit.find), std::string::npos) << m.name << ": '" << edit.find << "' not in " << edit.file;
        }
        EXPECT_NO_THROW(raster::checkEdits(m)) << m.name;
    }
}

TEST(MutationCatalog, AStaleEditFailsLoudlyNamingMutantAndText) {
    raster::Mutation stale;
    stale.name = "stale-mutant";
    stale.edits = {{"shading/blinn_phong.glsl", "text that is not in the file", "x"}};
    try {
        raster::checkEdits(stale);
        FAIL() << "a stale edit applied";
    } catch (const std::logic_error& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("stale-mutant"), std::string::npos) << what;
        EXPECT_NE(what.find("text that is not in the file"), std::string::npos) << what;
        EXPECT_NE(what.find("shading/blinn_phong.glsl"), std::string::npos) << what;
    }
    raster::ProgramKey key;
    key.directionalLights = 1;
    EXPECT_THROW(raster::surfaceSources(key, &stale), std::logic_error);
    EXPECT_THROW(renderer().setMutation(&stale), std::logic_error);
    EXPECT_EQ(renderer().mutation(), nullptr) << "a rejected mutation is not planted";

    raster::Mutation elsewhere;
    elsewhere.name = "wrong-file";
    elsewhere.edits = {{"raster/shaders/probe.frag", "void", "void"}};
    EXPECT_THROW(raster::checkEdits(elsewhere), std::logic_error) << "probe.frag is not a surface piece";
}

TEST(MutationCatalog, ApplyEditsReplacesEveryOccurrenceInOrder) {
    raster::Mutation m;
    m.name = "test";
    m.edits = {{"f", "ab", "abab"}, {"f", "b-a", "c"}, {"g", "x", "y"}};
    EXPECT_EQ(raster::applyEdits(m, "f", "ab-ab"), "abacbab") << "no rescan inside a replacement; edits in order";
    EXPECT_EQ(raster::applyEdits(m, "h", "unchanged"), "unchanged");
}

// ---------------------------------------------------------------------------------
// The programs.

// The normal path passes no mutation; a mutation with nothing in it builds the same
// text, and that text holds every embedded file byte for byte as it is in the tree.
TEST(MutationPrograms, TheUnmutatedTextIsTheNormalBuilds) {
    const raster::Mutation nothing{"nothing", "no edit", {}};
    const char* files[] = {"shading/blinn_phong.glsl", "raster/shaders/uniforms.glsl", "raster/shaders/lighting.glsl",
                           "raster/shaders/interface.glsl"};
    for (const raster::ProgramKey& key : surfaceKeys()) {
        const raster::StageSources normal = raster::surfaceSources(key);
        const raster::StageSources none = raster::surfaceSources(key, nullptr);
        const raster::StageSources empty = raster::surfaceSources(key, &nothing);
        EXPECT_EQ(none.vertex.text(), normal.vertex.text()) << raster::describe(key);
        EXPECT_EQ(none.fragment.text(), normal.fragment.text()) << raster::describe(key);
        EXPECT_EQ(empty.vertex.text(), normal.vertex.text()) << raster::describe(key);
        EXPECT_EQ(empty.fragment.text(), normal.fragment.text()) << raster::describe(key);
        for (const char* file : files) {
            const std::string text = readWholeFile(kSource / file);
            EXPECT_NE(normal.vertex.text().find(text), std::string::npos) << file;
            EXPECT_NE(normal.fragment.text().find(text), std::string::npos) << file;
        }
        EXPECT_NE(normal.vertex.text().find(readWholeFile(kSource / "raster/shaders/surface.vert")), std::string::npos);
        EXPECT_NE(normal.fragment.text().find(readWholeFile(kSource / "raster/shaders/surface.frag")),
                  std::string::npos);
    }
}

// A text mutant changes the program text (its edits apply before the preprocessor, so
// to every specialisation's text).
TEST(MutationPrograms, EveryTextMutantChangesTheProgram) {
    for (const raster::Mutation& m : raster::shadingMutants()) {
        if (m.edits.empty()) continue;
        for (const raster::ProgramKey& key : surfaceKeys()) {
            const raster::StageSources normal = raster::surfaceSources(key);
            const raster::StageSources mutated = raster::surfaceSources(key, &m);
            EXPECT_TRUE(normal.vertex.text() != mutated.vertex.text() ||
                        normal.fragment.text() != mutated.fragment.text())
                << m.name << " " << raster::describe(key);
        }
    }
}

// Every mutant's programs compile and link under OSMesa (the program's link-time checks
// of the uniform layout and outputs included), and it renders every mode without a GL
// error and without a NaN or infinity in any layer.
TEST(MutationPrograms, EveryMutantCompilesLinksAndRenders) {
    const scenes::Scene scenesToRender[] = {parse(kEveryLightScene), parse(kOneLightScene)};
    for (const raster::Mutation& m : raster::shadingMutants()) {
        ASSERT_NO_THROW(renderer().setMutation(&m)) << m.name;
        for (const scenes::Scene& scene : scenesToRender) {
            for (scenes::ShadingMode mode : {scenes::ShadingMode::flat, scenes::ShadingMode::gouraud,
                                             scenes::ShadingMode::phong}) {
                try {
                    const Frame frame = renderer().render(scene, mode);
                    EXPECT_EQ(nonFinite(frame), "") << m.name << " " << scenes::toString(mode);
                } catch (const std::exception& error) {
                    ADD_FAILURE() << m.name << " " << scenes::toString(mode) << ": " << error.what();
                }
            }
        }
    }
    renderer().setMutation(nullptr);
}

// Rendering with no mutation after a mutant gives the frames a renderer that never saw
// one gives, bit for bit: the mutant's programs, uploads and GL state do not linger.
TEST(MutationPrograms, UnmutatedFramesAreBitIdenticalBeforeAndAfterAMutant) {
    const scenes::Scene scene = parse(kEveryLightScene);
    for (scenes::ShadingMode mode : {scenes::ShadingMode::flat, scenes::ShadingMode::gouraud, scenes::ShadingMode::phong}) {
        raster::RasterRenderer fresh;
        const Frame expected = fresh.render(scene, mode);
        raster::RasterRenderer used;
        for (const raster::Mutation& m : raster::shadingMutants()) {
            used.setMutation(&m);
            used.render(scene, mode);
            EXPECT_EQ(used.programCount(), 1u) << m.name;
        }
        used.setMutation(nullptr);
        EXPECT_EQ(used.programCount(), 0u) << "setMutation empties the program cache";
        const Frame after = used.render(scene, mode);
        std::string where;
        EXPECT_TRUE(bitIdentical(expected, after, where)) << scenes::toString(mode) << ": " << where;
    }
}

// The switches that are not GLSL text change the frame where they should.
TEST(MutationPrograms, UploadAndGlSwitchesChangeTheFrame) {
    const scenes::Scene scene = parse(kEveryLightScene);
    const Frame flat = renderer().render(scene, scenes::ShadingMode::flat);
    const Frame phong = renderer().render(scene, scenes::ShadingMode::phong);
    std::string where;
    for (const char* name : {"provoking-vertex-first", "normal-from-wrong-vertex", "light-not-in-eye-space"}) {
        const raster::Mutation* m = raster::findMutant(name);
        ASSERT_NE(m, nullptr) << name;
        renderer().setMutation(m);
        EXPECT_FALSE(bitIdentical(flat, renderer().render(scene, scenes::ShadingMode::flat), where)) << name;
        if (!m->firstProvokingVertex) {
            EXPECT_FALSE(bitIdentical(phong, renderer().render(scene, scenes::ShadingMode::phong), where)) << name;
        }
    }
    renderer().setMutation(nullptr);
}

// ---------------------------------------------------------------------------------
// `shadecheck mutate`, end to end.

const std::string kQuad = (kSource / "scenes/catalog/analytic/quad-directional.scene").string();

// On the flat quad under a directional light, treating the light as a point changes
// every pixel, but the normal matrix is a rotation, so the modelview transforms the
// normal as well as its inverse transpose does: one mutant killed, one equivalent there
// (it cannot change this scene), so every live mutant is killed: exit 0.
TEST(MutateCommand, PrintsTheKillMatrixAndTellsAnEquivalentMutantFromASurvivor) {
    TempDir dir("mutate");
    const std::string json = dir.file("mutate.json");
    const auto result = runCommand(kBinary + " mutate " + kQuad +
                                   " --mutants directional-as-point,normal-by-modelview --size 64x64 --json " + json);
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_NE(result.out.find("baseline: the unmutated build passes all 3 cases"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("kill matrix"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("directional-as-point  X   1/1"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("normal-by-modelview   =   0/1  equivalent everywhere"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("\n  1  analytic/quad-directional\n"), std::string::npos) << result.out;
    EXPECT_EQ(result.out.find("SURVIVED"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("EQUIVALENT on every scene"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("kill rate: 1/1 live mutants killed (100%; 1 equivalent on every scene)"),
              std::string::npos) << result.out;
    // (Sanitizer builds may add their leak report's summary to stderr, so only the
    // progress bar's absence is checked.)
    EXPECT_EQ(result.err.find("mutate:"), std::string::npos) << "no progress bar when stderr is not a terminal";

    const nlohmann::json j = nlohmann::json::parse(readWholeFile(json));
    EXPECT_EQ(j["schema"], "shadecheck.mutate");
    EXPECT_EQ(j["baseline"]["passed"], true);
    ASSERT_EQ(j["mutants"].size(), 2u);
    EXPECT_EQ(j["mutants"][0]["name"], "directional-as-point");
    EXPECT_EQ(j["mutants"][0]["killed"], true);
    EXPECT_EQ(j["mutants"][0]["cells"][0]["mode"], "flat");
    EXPECT_EQ(j["mutants"][1]["killed"], false);
    EXPECT_EQ(j["mutants"][1]["equivalent"], true);
    EXPECT_EQ(j["mutants"][1]["cells"][0]["largestChange"], 0.0);
    EXPECT_EQ(j["killed"], 1);
    EXPECT_EQ(j["live"], 1);
    EXPECT_EQ(j["total"], 2);
}

TEST(MutateCommand, PassesWhenEveryMutantIsKilled) {
    const auto result = runCommand(kBinary + " mutate " + kQuad +
                                   " --mutants directional-as-point,eye-vector-reversed --size 64x64");
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_NE(result.out.find("kill rate: 2/2 live mutants killed (100%"), std::string::npos) << result.out;
}

// A gate the unmutated build breaches is a false alarm: the command names it and runs
// no mutant.
TEST(MutateCommand, AFailingBaselineIsAFalseAlarm) {
    TempDir dir("mutate");
    std::string scene = readWholeFile(kQuad);
    scene += "expect phong interior.max < 0\n";
    const std::string path = dir.write("impossible.scene", scene);
    const auto result = runCommand(kBinary + " mutate " + path + " --mutants directional-as-point --size 32x32");
    EXPECT_EQ(result.exitCode, 2) << result.out << result.err;
    EXPECT_NE(result.out.find("FALSE ALARM"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("[phong] implementation.interior.max < 0"), std::string::npos) << result.out;
    EXPECT_EQ(result.out.find("kill matrix"), std::string::npos) << result.out;
}

// Issue 14: a scene that cannot be read keeps its column, marked E, the others still run,
// and the matrix being incomplete, the exit code is 4.
TEST(MutateCommand, AnUnreadSceneIsMarkedAndTheOthersRun) {
    TempDir dir("mutate");
    const std::string bad = dir.write("bad.scene", "size 8 8\nfrobnicate\n");
    const std::string json = dir.file("mutate.json");
    const auto result = runCommand(kBinary + " mutate " + kQuad + " " + bad +
                                   " --mutants directional-as-point --size 64x64 --json " + json);
    EXPECT_EQ(result.exitCode, 4) << result.out << result.err;
    EXPECT_EQ(result.err.rfind(bad + ":2:1: ", 0), 0u) << result.err;
    EXPECT_NE(result.out.find("ERROR " + dir.path.filename().string() + "/bad: not read, not run: " + bad + ":2:1: "),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("baseline: the unmutated build passes all 3 cases (1 scenes x 3 modes)"),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("directional-as-point  X  E   1/1"), std::string::npos) << result.out;
    const nlohmann::json j = nlohmann::json::parse(readWholeFile(json));
    EXPECT_TRUE(j["scenes"][0]["error"].is_null());
    EXPECT_EQ(j["scenes"][1]["error"].get<std::string>().rfind(bad + ":2:1: ", 0), 0u) << j["scenes"][1];
    EXPECT_EQ(j["mutants"][0]["cells"][0]["killed"], true);
    EXPECT_EQ(j["mutants"][0]["cells"][1]["error"], true);
    EXPECT_EQ(j["killed"], 1);
}

// On the sheared box every visible face is lit (N.L > 0), so N.L unclamped moves only
// three silhouette pixels that the rasterizer covers and the tracer does not (coverage:
// no traced surface to compare with). Equivalent where the gates judge, said so, and the
// change is kept apart from the one the gates can see.
TEST(MutateCommand, AMutantThatMovesOnlyUnjudgedPixelsIsEquivalentThere) {
    TempDir dir("mutate");
    const std::string json = dir.file("mutate.json");
    const std::string box = (kSource / "scenes/catalog/analytic/sheared-box.scene").string();
    const auto result = runCommand(kBinary + " mutate " + box + " --mutants ndotl-not-clamped --json " + json);
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_NE(result.out.find("analytic/sheared-box: equivalent where the gates judge; it moved only pixels they cannot"),
              std::string::npos)
        << result.out;
    const nlohmann::json cell = nlohmann::json::parse(readWholeFile(json))["mutants"][0]["cells"][0];
    EXPECT_EQ(cell["equivalent"], true);
    EXPECT_GT(cell["largestChange"].get<double>(), 0.1) << cell;
    EXPECT_LE(cell["judgedChange"].get<double>(), 1e-6) << cell;
}

// The scene's own radiance and lobe set the budget, not the catalog's: without their
// expect lines, shininess 1e6 (whose old budget was 0.5 on every pixel) and lights of
// 1e6 on channels the materials barely reflect kill what they can show.
TEST(MutateCommand, TheBuiltInBudgetKillsOnGlossyAndBrightScenes) {
    TempDir dir("mutate");
    std::string scenes;
    for (const char* name : {"shininess-1e6", "bright-lights"}) {
        std::ifstream in(kSource / "scenes/catalog/stress" / (std::string(name) + ".scene"));
        std::string line, text;
        while (std::getline(in, line)) {
            if (line.rfind("expect", 0) != 0) text += line + "\n";
        }
        scenes += " " + dir.write(std::string(name) + ".scene", text);
    }
    const std::string json = dir.file("mutate.json");
    const auto result = runCommand(kBinary + " mutate" + scenes +
                                   " --mutants ndotl-not-clamped,screen-space-interpolation --json " + json);
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    const nlohmann::json j = nlohmann::json::parse(readWholeFile(json));
    ASSERT_EQ(j["mutants"].size(), 2u);
    EXPECT_EQ(j["mutants"][0]["cells"][0]["killed"], true) << "ndotl-not-clamped on shininess 1e6";
    EXPECT_EQ(j["mutants"][1]["cells"][1]["killed"], true) << "screen-space-interpolation under bright lights";
}

TEST(MutateCommand, AnUnknownMutantIsAnInputError) {
    const auto result = runCommand(kBinary + " mutate " + kQuad + " --mutants no-such-bug");
    EXPECT_EQ(result.exitCode, 4) << result.out << result.err;
    EXPECT_NE(result.err.find("no-such-bug"), std::string::npos) << result.err;
}

}  // namespace
