// End-to-end tests of `shadecheck verify --shader`: the corpus of tests/shaders (correct
// and buggy hw2 and lecture shaders the project wrote), each with its exit code and the
// words its output must hold (its diagnosis, its warning or its error).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <cmath>

#include "image/aov.h"
#include "raster/raster_renderer.h"
#include "raster/user_mutants.h"
#include "raster/user_program.h"
#include "scenes/parser.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace {

using shadecheck::test_support::CommandResult;
using shadecheck::test_support::readWholeFile;
using shadecheck::test_support::runCommand;
using shadecheck::test_support::TempDir;

const std::string binary = SHADECHECK_BINARY;
const std::string shaders = std::string(SHADECHECK_SOURCE_DIR) + "/tests/shaders/";
const std::string scene = shaders + "hw2-check.scene";
const std::string catalog = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/";

struct CorpusCase {
    std::string name;       // the test's name
    std::string arguments;  // after `verify SCENE`
    int exitCode;
    std::vector<std::string> said;  // each must occur in stdout + stderr
};

void PrintTo(const CorpusCase& c, std::ostream* out) { *out << c.name; }

class ShaderCorpus : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(ShaderCorpus, ExitCodeAndDiagnosis) {
    const CorpusCase& c = GetParam();
    const CommandResult result = runCommand(binary + " verify " + scene + " " + c.arguments);
    const std::string output = result.out + result.err;
    EXPECT_EQ(result.exitCode, c.exitCode) << output;
    for (const std::string& words : c.said) EXPECT_NE(output.find(words), std::string::npos) << words << "\n" << output;
}

std::string shader(const std::string& file) { return "--shader " + shaders + file; }
// The course-style correct hw2 shader the diagnosis plants its bugs in.
const std::string reference = "--shader " + std::string(SHADECHECK_SOURCE_DIR) + "/raster/shaders/hw2_reference.frag";
const std::string lectureReference =
    "--shader " + std::string(SHADECHECK_SOURCE_DIR) + "/raster/shaders/lecture_reference.frag";

INSTANTIATE_TEST_SUITE_P(
    Corpus, ShaderCorpus,
    ::testing::Values(
        CorpusCase{"hw2_course_style", reference, 0,
                   {"interface hw2 (detected from the uniforms lightposn, lightcolor, numused, enablelighting, emission)",
                    "no pixel changed"}},
        CorpusCase{"hw2_transforms_in_own_vertex_shader",
                   shader("hw2-eye-space.frag.glsl") + " --vertex " + shaders + "hw2-eye-space.vert.glsl", 0, {"pass"}},
        CorpusCase{"lecture_mytest3", shader("lecture-mytest3.frag.glsl"), 0, {"interface lecture (detected"}},
        CorpusCase{"lecture_compact_style", shader("lecture-compact.frag.glsl"), 0, {"interface lecture (detected"}},
        CorpusCase{"lecture_forced", shader("lecture-mytest3.frag.glsl") + " --interface lecture", 0,
                   {"interface lecture (--interface)"}},
        CorpusCase{"hw2_undefined_uniform_warns", shader("hw2-extra-uniform.frag.glsl"), 1,
                   {"uniform 'glossiness' is declared but the hw2 interface does not define it"}},
        CorpusCase{"hw2_all_slots_harmless_warns", shader("hw2-all-slots.frag.glsl"), 1,
                   {"the shader reads lights beyond numused (harmless here"}},
        CorpusCase{"hw2_emission_missing", shader("hw2-emission-missing.frag.glsl"), 2,
                   {"emission is missing: the error equals -1.00 x emission on every covered pixel",
                    "behaves exactly like emission-missing (emission left out of the constant part) on this scene"}},
        CorpusCase{"hw2_diffuse_doubled", shader("hw2-diffuse-doubled.frag.glsl"), 2,
                   {"diffuse is weighted 2.00 instead of 1"}},
        CorpusCase{"hw2_normal_not_transformed", shader("hw2-normal-not-transformed.frag.glsl"), 2,
                   {"is no multiple of the formula's terms", "the vectors differ",
                    "behaves exactly like normal-not-transformed (the object-space normal"}},
        // normalize(0) is NaN, but llvmpipe's max(NaN, 0.0) is 0: harmless on this driver.
        CorpusCase{"hw2_lights_beyond_numused_nan_masked", shader("hw2-beyond-numused.frag.glsl"), 1,
                   {"the shader reads lights beyond numused (harmless here"}},
        CorpusCase{"hw2_lights_beyond_numused_visible", shader("hw2-ambient-per-slot.frag.glsl"), 2,
                   {"the shader reads lights beyond numused (and the frame with the slots zero fails)",
                    "ambient is weighted 10.00 instead of 1"}},
        CorpusCase{"lecture_direction_not_normalized", shader("lecture-direction-not-normalized.frag.glsl"), 2,
                   {"the vectors differ", "behaves exactly like direction-not-normalized (light0's direction"}},
        CorpusCase{"lecture_reference_passes", lectureReference, 0, {"interface lecture (detected"}},
        CorpusCase{"hw2_accumulator_uninitialized", shader("hw2-accumulator-uninitialized.frag.glsl"), 2,
                   {"hw2-accumulator-uninitialized.frag.glsl:23:9: 'sum' is read before it is written (declared at "
                    "line 19 without a value): GLSL leaves its value undefined",
                    "accumulator-not-initialized (the color sum declared without a value"}},
        CorpusCase{"hw2_normal_divided_by_w", shader("hw2-normal-divided-by-w.frag.glsl"), 2,
                   {"behaves exactly like normal-divided-by-w (the normal transformed as a point"}},
        CorpusCase{"vertices_elsewhere_is_coverage",
                   reference + " --vertex " + shaders + "hw2-shifted.vert.glsl", 2,
                   {"diagnosis: coverage differs", "the vertex shader puts vertices elsewhere"}},
        CorpusCase{"compile_error_at_the_users_line", shader("hw2-syntax-error.frag.glsl"), 4,
                   {"hw2-syntax-error.frag.glsl:9:", "error"}},
        CorpusCase{"glsl_120_refused_with_what_to_change", shader("legacy-120.frag.glsl"), 4,
                   {"legacy-120.frag.glsl:8: #version 120 using gl_ModelViewMatrix, gl_NormalMatrix, gl_FragColor",
                    "core context", "gl_FragColor -> out vec4 fragColor"}},
        CorpusCase{"modes_do_not_apply", reference + " --modes gouraud", 4, {"--modes"}}),
    [](const ::testing::TestParamInfo<CorpusCase>& info) { return info.param.name; });

TEST(ShaderCheck, SceneTheInterfaceCannotExpressIsRefused) {
    const CommandResult result = runCommand(binary + " verify " + catalog + "analytic/sphere-point-attenuation.scene " +
                                            reference);
    EXPECT_EQ(result.exitCode, 4) << result.out << result.err;
    EXPECT_NE(result.out.find("the hw2 interface has no attenuation"), std::string::npos) << result.out;
}

TEST(ShaderCheck, LectureRefusesASecondPointLight) {
    const CommandResult result = runCommand(binary + " verify " + catalog + "analytic/three-lights-quad.scene " +
                                            shader("lecture-mytest3.frag.glsl"));
    EXPECT_EQ(result.exitCode, 4) << result.out << result.err;
    EXPECT_NE(result.out.find("the lecture interface has one directional light (light0) and one point light"),
              std::string::npos) << result.out;
}

TEST(ShaderCheck, ReportPageCarriesTheDiagnosis) {
    TempDir dir("shadecheck-shader-report");
    const CommandResult result = runCommand(binary + " report " + scene + " " + shader("hw2-emission-missing.frag.glsl") +
                                            " -o " + (dir.path / "r").string());
    EXPECT_EQ(result.exitCode, 2) << result.out << result.err;
    const std::string page = readWholeFile(dir.path / "r" / "index.html");
    EXPECT_NE(page.find("emission is missing"), std::string::npos);
}

// The page shows the case's diagnosis above its pictures and the run's at the top: both
// travel in the page's data (the case's notes, the run's runNotes).
TEST(ShaderCheck, ReportPageCarriesTheRunsDiagnosis) {
    TempDir dir("shadecheck-shader-report-run");
    const CommandResult result =
        runCommand(binary + " report " + shader("hw2-emission-missing.frag.glsl") + " -q -o " + (dir.path / "r").string());
    EXPECT_EQ(result.exitCode, 2) << result.out << result.err;
    const std::string page = readWholeFile(dir.path / "r" / "index.html");
    EXPECT_NE(page.find("\"runNotes\":[\"diagnosis over the 3 scenes: behaves exactly like emission-missing"),
              std::string::npos);
    EXPECT_NE(page.find("id=\"case-diagnosis\""), std::string::npos);
}

TEST(ShaderCheck, JsonCarriesTheProbeAndTheNotes) {
    TempDir dir("shadecheck-shader-json");
    const std::string json = (dir.path / "v.json").string();
    const CommandResult result = runCommand(binary + " verify " + scene + " " + shader("hw2-all-slots.frag.glsl") +
                                            " --json " + json);
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    const std::string text = readWholeFile(json);
    EXPECT_NE(text.find("probe.unused_light_slots.changed_pixels"), std::string::npos) << text;
    EXPECT_NE(text.find("\"shader\""), std::string::npos) << text;
}

// The shipped set catches every student bug of each catalog, and the references pass
// clean there (mutate --interface: exit 0 only then).
TEST(ShaderCheck, ShippedScenesCatchEveryHw2Bug) {
    const CommandResult result = runCommand(binary + " mutate --interface hw2");
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    const auto mutants = shadecheck::raster::userMutants(shadecheck::raster::ShaderInterface::hw2);
    EXPECT_NE(result.out.find("PASS: " + std::to_string(mutants.size()) + " of " + std::to_string(mutants.size()) +
                              " hw2 bugs caught"), std::string::npos) << result.out;
    for (const auto& mutant : mutants) EXPECT_NE(result.out.find(std::string(mutant.name) + ": "), std::string::npos) << mutant.name;
}

TEST(ShaderCheck, ShippedScenesCatchEveryLectureBug) {
    const CommandResult result = runCommand(binary + " mutate --interface lecture");
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    const auto mutants = shadecheck::raster::userMutants(shadecheck::raster::ShaderInterface::lecture);
    EXPECT_NE(result.out.find("PASS: " + std::to_string(mutants.size()) + " of " + std::to_string(mutants.size()) +
                              " lecture bugs caught"), std::string::npos) << result.out;
    // The lecture interface has two lights: the five-light scene is not its.
    EXPECT_EQ(result.out.find("many-lights"), std::string::npos) << result.out;
}

// On a scene where a bug cannot show, mutate says so: the mutant passes clean there.
TEST(ShaderCheck, MutateMarksABugThatCannotShowOnTheScene) {
    const CommandResult result =
        runCommand(binary + " mutate --interface hw2 " + catalog + "shader/many-lights.scene");  // no emission
    EXPECT_EQ(result.exitCode, 2) << result.out << result.err;
    EXPECT_NE(result.out.find(".  emission-missing: NOT CAUGHT on any scene"), std::string::npos) << result.out;
}

// Every mutant's edits apply to its reference (mutantProgram throws otherwise) and the
// mutant differs from the reference: no mutant is the reference itself.
TEST(ShaderCheck, EveryMutantEditsItsReference) {
    namespace raster = shadecheck::raster;
    for (raster::ShaderInterface i : {raster::ShaderInterface::hw2, raster::ShaderInterface::lecture}) {
        const raster::UserProgram reference = raster::referenceProgram(i);
        ASSERT_FALSE(raster::userMutants(i).empty());
        for (const raster::UserMutant& mutant : raster::userMutants(i)) {
            const raster::UserProgram program = raster::mutantProgram(i, mutant);
            EXPECT_NE(program.fragment.text, reference.fragment.text) << mutant.name;
            EXPECT_EQ(program.vertex.text, reference.vertex.text) << mutant.name;
        }
    }
}

TEST(ShaderCheck, WithoutSceneTheShippedSetRunsAndTheDiagnosisCountsScenes) {
    TempDir dir("shadecheck-shader-shipped");
    const std::string json = (dir.path / "v.json").string();
    const CommandResult result =
        runCommand(binary + " verify " + shader("hw2-emission-missing.frag.glsl") + " --json " + json);
    EXPECT_EQ(result.exitCode, 2) << result.out << result.err;
    EXPECT_NE(result.out.find("scenes: the shader check's shipped set for hw2: scenes/catalog/shader/"), std::string::npos)
        << result.out;
    // Emission shows on one scene only; on the other two the bug behaves like a correct
    // shader, and so like the mutant: 3 of 3.
    const std::string summary = "diagnosis over the 3 scenes: behaves exactly like emission-missing (emission left out "
                                "of the constant part) on 3 of 3 scenes";
    EXPECT_NE(result.out.find(summary), std::string::npos) << result.out;
    EXPECT_NE(readWholeFile(json).find(summary), std::string::npos);
}

// A shader that only warns (it reads the zero slots harmlessly) is named no bug: on a
// scene without emission it equals emission-missing too, which would mislead.
TEST(ShaderCheck, AWarnedShaderIsNamedNoBug) {
    const CommandResult result = runCommand(binary + " verify " + shader("hw2-all-slots.frag.glsl"));
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    EXPECT_EQ(result.out.find("behaves exactly like"), std::string::npos) << result.out;
}

TEST(ShaderCheck, WithoutSceneOrShaderVerifyIsAnInputError) {
    const CommandResult result = runCommand(binary + " verify");
    EXPECT_EQ(result.exitCode, 4) << result.out << result.err;
    EXPECT_NE((result.out + result.err).find("give at least one scene file"), std::string::npos) << result.err;
}

TEST(ShaderCheck, UninitializedReadsAreTheSureOnes) {
    using shadecheck::raster::uninitializedReads;
    const auto names = [](std::string_view text) {
        std::vector<std::string> out;
        for (const auto& read : uninitializedReads(text)) out.push_back(read.name + "@" + std::to_string(read.line));
        return out;
    };
    using V = std::vector<std::string>;
    // Read: compound assignment, on an assignment's right, returned, incremented, swizzled.
    EXPECT_EQ(names("void main() {\n  vec4 a;\n  a += b;\n}"), V{"a@3"});
    EXPECT_EQ(names("void main() {\n  vec3 s;\n  c = s * 2.0;\n}"), V{"s@3"});
    EXPECT_EQ(names("float f() {\n  float x;\n  return x;\n}"), V{"x@3"});
    EXPECT_EQ(names("void main() { int n; n++; }"), V{"n@1"});
    EXPECT_EQ(names("void main() { vec4 r; r.rgb += c; }"), V{"r@1"});
    // Not read first: written, written in both branches, a member written, passed to a
    // call (maybe an out parameter), given a value, a global or a struct member, a comment.
    EXPECT_EQ(names("void main() { vec4 a; a = b; a += c; }"), V{});
    EXPECT_EQ(names("void main() { vec3 d; if (w == 0.0) d = x; else d = y; e = d; }"), V{});
    EXPECT_EQ(names("void main() { vec4 r; r.x = 1.0; }"), V{});
    EXPECT_EQ(names("void main() { vec3 n; compute(n); }"), V{});
    EXPECT_EQ(names("void main() { vec4 a = vec4(0); a += b; }"), V{});
    EXPECT_EQ(names("out vec4 fragColor;\nvoid main() { fragColor = c; }"), V{});
    EXPECT_EQ(names("struct S { vec3 p; };\nvoid main() { S s; s.p = q; }"), V{});
    EXPECT_EQ(names("void main() {\n  // vec4 a; a += b;\n}"), V{});
    // The corpus's correct shaders have none.
    for (const char* file : {"lecture-mytest3.frag.glsl", "lecture-compact.frag.glsl", "hw2-eye-space.frag.glsl",
                             "hw2-all-slots.frag.glsl"}) {
        EXPECT_EQ(names(readWholeFile(shaders + file)), V{}) << file;
    }
}

TEST(ShaderCheck, DeclaredUniformsSkipCommentsAndSplitLists) {
    const auto names = shadecheck::raster::declaredUniforms(
        "// uniform vec4 commented;\nuniform vec4 ambient, diffuse;\n/* uniform int hidden; */\n"
        "uniform vec4 lightposn[10];\nuniform highp float shininess = 1.0;\n");
    EXPECT_EQ(names, (std::vector<std::string>{"ambient", "diffuse", "lightposn", "shininess"}));
}

TEST(ShaderCheck, DriverLogLinesGetTheUsersFile) {
    EXPECT_EQ(shadecheck::raster::locateDriverLog("0:12(5): error: syntax error\n", "my.frag"),
              "my.frag:12:5: error: syntax error\n");
}

}  // namespace
