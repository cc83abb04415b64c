// Tests of the parser's error reporting: every malformed scene is rejected with the
// file, line and column of the offending token and a message that says what was
// expected (SCENE_LANGUAGE.md, "Syntax"). The expected locations are counted by hand
// from the scene text; columns are 1-based and count bytes, so a tab is one column.
//
// Conventions the contract leaves open, fixed here:
// - too few arguments: the column where the first missing argument would start, one
//   space after the last token ("size 640" -> column 10);
// - too many arguments: the column of the first extra token;
// - a missing `camera`: reported at the end of the file (for text ending in '\n', line
//   count + 1, column 1: where an editor puts the cursor at the end of the file);
// - a bad vector (a direction, a position): the column of its first component;
// - what is checked only after the last line (eye-space range, the projection): the
//   column of the declaring command (the camera's fovy for a fovy too small).
#include "scenes/parser.h"

#include <cmath>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::scenes {
namespace {

// Lines 1 and 2 of most cases: shared commands only, so they fix no dialect.
const std::string header = "size 100 100\ncamera 0 0 5 0 0 0 0 1 0 45\n";
// Three vertices for `tri` cases: lines 3..5 after the header.
const std::string threeVertices = "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n";

struct ErrorCase {
    std::string name;  // the test's name suffix
    std::string text;
    int line;
    int column;
    std::vector<std::string> mustContain;  // substrings of SceneError::detail
};

// gtest prints parameters in failure messages; the default would dump bytes.
void PrintTo(const ErrorCase& errorCase, std::ostream* out) { *out << errorCase.name; }

Scene parse(std::string_view text, const ParseOptions& options = {}) {
    return parseSceneText(text, "test.scene", SHADECHECK_SOURCE_DIR "/tests", options);
}

// Checks that `text` fails with exactly this location and a message with every needle.
void expectSceneError(const std::string& text, int line, int column,
                      const std::vector<std::string>& mustContain, const ParseOptions& options = {}) {
    try {
        parse(text, options);
        ADD_FAILURE() << "expected a SceneError at " << line << ":" << column
                      << ", but the scene parsed:\n" << text;
    } catch (const SceneError& error) {
        const std::string what = error.what();
        const std::string prefix = "test.scene:" + std::to_string(line) + ":" + std::to_string(column) + ": ";
        EXPECT_EQ(error.location.file, "test.scene") << what;
        EXPECT_EQ(error.location.line, line) << what;
        EXPECT_EQ(error.location.column, column) << what;
        EXPECT_TRUE(what.starts_with(prefix)) << "what(): " << what << "\nexpected prefix: " << prefix;
        EXPECT_EQ(what, error.location.toString() + ": " + error.detail);
        for (const std::string& needle : mustContain) {
            EXPECT_NE(error.detail.find(needle), std::string::npos)
                << "message lacks \"" << needle << "\": " << what;
        }
    } catch (const std::exception& error) {
        ADD_FAILURE() << "expected a SceneError, got another exception: " << error.what();
    }
}

// Every `from` in `text` replaced by `to` (single characters are all this file needs).
std::string replaceAll(const std::string& text, char from, std::string_view to) {
    std::string result;
    for (char c : text) {
        if (c == from) result.append(to);
        else result.push_back(c);
    }
    return result;
}

// clang-format off
const std::vector<ErrorCase> errorCases = {
    // --- arity: too few (column where the missing number would go) and too many ------
    {"PointTooFew", header + "point 1 2 3 1 1\n", 3, 17, {"'point' takes 6 numbers (x y z r g b), got 5"}},
    {"PointTooMany", header + "point 1 2 3 1 1 1 7\n", 3, 19, {"'point' takes 6 numbers", "got 7"}},
    {"DirectionalTooFew", header + "directional 0 0 1 1 1\n", 3, 23, {"'directional' takes 6 numbers", "got 5"}},
    {"CameraTooFew", "size 100 100\ncamera 0 0 5 0 0 0 0 1 0\n", 2, 26, {"'camera' takes 10 numbers", "got 9"}},
    {"CameraTooMany", "size 100 100\ncamera 0 0 5 0 0 0 0 1 0 45 9\n", 2, 29, {"'camera' takes 10 numbers", "got 11"}},
    {"SizeTooFew", "size 640\ncamera 0 0 5 0 0 0 0 1 0 45\n", 1, 10, {"'size' takes 2 numbers", "got 1"}},
    {"SizeTooMany", "size 640 480 3\ncamera 0 0 5 0 0 0 0 1 0 45\n", 1, 14, {"'size' takes 2 numbers", "got 3"}},
    {"TranslateTooFew", header + "translate 1 2\n", 3, 15, {"'translate' takes 3 numbers", "got 2"}},
    {"TranslateTooMany", header + "translate 1 2 3 4\n", 3, 17, {"'translate' takes 3 numbers", "got 4"}},
    {"TriTooFew", header + threeVertices + "tri 0 1\n", 6, 9, {"'tri' takes 3 numbers", "got 2"}},
    {"LightWithSevenNumbers", header + "light 1 2 3 0 1 1 1\n", 3, 21, {"'light' takes 8 numbers", "got 7"}},
    {"PopTransformWithArgument", header + "pushTransform\npopTransform 1\n", 4, 14, {"'popTransform'", "got 1"}},
    {"DialectWithoutWord", "dialect\n" + header, 1, 9, {"'dialect'", "got 0"}},

    // --- numbers: the column is the bad token's -------------------------------------
    {"NumberIsWord", header + "translate 1 abc 3\n", 3, 13, {"number", "'abc'"}},
    {"NumberWithFloatSuffix", header + "translate 1 1.0f 3\n", 3, 13, {"number", "'1.0f'"}},
    {"NumberWithTwoPoints", header + "translate 1 1..2 3\n", 3, 13, {"number", "'1..2'"}},
    {"NumberWithTwoSigns", header + "translate 1 --1 3\n", 3, 13, {"number", "'--1'"}},
    {"NumberInHex", header + "translate 1 0x10 3\n", 3, 13, {"number", "'0x10'"}},
    {"NumberNan", header + "translate 1 nan 3\n", 3, 13, {"finite", "'nan'"}},
    {"NumberInf", header + "translate inf 0 0\n", 3, 11, {"finite", "'inf'"}},
    {"NumberMinusInf", header + "scale 1 1 -inf\n", 3, 11, {"finite", "'-inf'"}},
    {"NumberBeyondDouble", header + "translate 0 0 1e999\n", 3, 15, {"range", "'1e999'"}},
    {"NumberBeyondFloat", header + "translate 0 0 1e39\n", 3, 15, {"float", "'1e39'"}},

    // --- commands and the transform stack -------------------------------------------
    {"UnknownCommand", header + "sphre 0 0 0 1\n", 3, 1, {"unknown command", "'sphre'"}},
    {"UnknownCommandIndented", header + "   frobnicate 1\n", 3, 4, {"unknown command", "'frobnicate'"}},
    {"PopOnEmptyStack", header + "pushTransform\npopTransform\npopTransform\n", 5, 1, {"'popTransform'", "empty"}},
    {"RotateAboutZeroAxis", header + "rotate 0 0 0 30\n", 3, 8, {"axis"}},
    {"ScaleByZero", header + "scale 0 1 1\n", 3, 7, {"'scale' by 0"}},

    // --- triangle indices: located at the index token -------------------------------
    {"TriIndexOutOfRange", header + threeVertices + "tri 0 1 3\n", 6, 9, {"'3'", "out of range", "0..2"}},
    {"TriIndexNegative", header + threeVertices + "tri 0 -1 2\n", 6, 7, {"'-1'", "out of range"}},
    {"TriIndexNotInteger", header + threeVertices + "tri 0 1.5 2\n", 6, 7, {"'1.5'", "integer"}},
    {"TriWithNoVertices", header + "tri 0 1 2\n", 3, 5, {"out of range", "0 vertices"}},
    {"TrinormalIndexesTheNormalPile",
     header + "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n"
              "vertexnormal 0 0 0 0 0 1\nvertexnormal 1 0 0 0 0 1\ntrinormal 0 1 2\n",
     9, 15, {"'2'", "vertexnormal", "out of range"}},

    // --- dialects: the first conflicting line ---------------------------------------
    {"MixedHw2LightThenHw3Point", header + "light 1 1 1 0 1 1 1 1\npoint 0 0 0 1 1 1\n", 4, 1, {"'point'", "mix"}},
    {"MixedHw2AmbientInHw3", header + "sphere 0 0 0 1\nambient .1 .1 .1 1\n", 4, 1, {"'ambient'", "mix"}},
    {"ForcedHw3ThenTeapot", "dialect hw3\n" + header + "teapot 1\n", 4, 1, {"'teapot'", "hw2", "mix"}},
    {"DialectNotFirst", "size 100 100\ndialect hw2\ncamera 0 0 5 0 0 0 0 1 0 45\n", 2, 1, {"'dialect'", "before"}},
    {"DialectUnknownWord", "dialect hw4\n" + header, 1, 9, {"'hw4'", "hw2", "hw3"}},

    // --- size -----------------------------------------------------------------------
    {"SizeMissing", "camera 0 0 5 0 0 0 0 1 0 45\nsize 100 100\n", 1, 1, {"'size'"}},
    {"SizeZero", "size 0 100\ncamera 0 0 5 0 0 0 0 1 0 45\n", 1, 6, {"width", "'0'"}},
    {"SizeHuge", "size 1000000 1000000\ncamera 0 0 5 0 0 0 0 1 0 45\n", 1, 6, {"width", "'1000000'"}},
    {"SizeNegative", "size 640 -480\ncamera 0 0 5 0 0 0 0 1 0 45\n", 1, 10, {"height", "'-480'"}},
    {"SizeNotInteger", "size 640.5 480\ncamera 0 0 5 0 0 0 0 1 0 45\n", 1, 6, {"integer", "'640.5'"}},
    {"SizeTooManyPixels", "size 16384 16384\ncamera 0 0 5 0 0 0 0 1 0 45\n", 1, 6, {"pixels"}},
    {"SecondSize", header + "size 10 10\n", 3, 1, {"second 'size'", "line 1"}},

    // --- lights ---------------------------------------------------------------------
    // attenuation: every coefficient >= 0 (a negative one lets c0 + c1 d + c2 d^2 reach 0
    // or go negative), not all 0, and 1/c0 finite; c0 = 0 alone is legal (see below).
    {"AttenuationNegative", header + "attenuation 1 -0.5 0\n", 3, 15, {"negative", "'-0.5'"}},
    {"AttenuationNegativeC0", header + "attenuation -1 0 1\n", 3, 13,
     {"'attenuation' c0 is negative ('-1')", "could reach 0 or go negative", "expected c0 >= 0"}},
    {"AttenuationNegativeC2", header + "attenuation 1 0 -2\n", 3, 17, {"'attenuation' c2 is negative ('-2')", "expected c2 >= 0"}},
    {"AttenuationAllZero", header + "attenuation 0 0 0\n", 3, 13,
     {"'attenuation' 0 0 0 divides by zero at every distance", "expected at least one coefficient greater than 0"}},
    {"AttenuationRoundsToZero", header + "attenuation 1e-50 0 0\n", 3, 13, {"rounds to 0 0 0 in 32-bit float", "divides by zero"}},
    {"AttenuationC0BelowFloatReciprocal", header + "attenuation 1e-40 1 0\n", 3, 13,
     {"c0 '1e-40'", "1/c0 overflows 32-bit float", "expected 0 or at least 3e-39"}},
    // Directions the engines normalize: nonzero, and (as written and under the current
    // transform) of a length whose square float can hold.
    {"DirectionalZeroLength", header + "directional 0 0 0 1 1 1\n", 3, 13,
     {"'directional' direction is zero, expected a nonzero vector towards the light"}},
    {"DirectionalTooShort", header + "directional 1e-20 0 0 1 1 1\n", 3, 13,
     {"'directional' direction has length 1e-20, too short to normalize in 32-bit float", "between 1e-18 and 1e18"}},
    {"DirectionalTooLong", header + "directional 0 1e19 0 1 1 1\n", 3, 13, {"length 1e19, too long"}},
    {"DirectionalShrunkByTransform", header + "scale 1e-10 1e-10 1e-10\ndirectional 1e-10 0 0 1 1 1\n", 4, 13,
     {"'directional' direction has length 1e-20 under the current transform", "too short"}},
    {"Hw2LightZeroDirection", header + "light 0 0 0 0 1 1 1 1\n", 3, 7,
     {"'light' with w = 0 is directional: its direction is zero", "expected a nonzero x y z towards the light"}},
    {"Hw2LightDirectionTooShort", header + "light 1e-30 0 0 0 1 1 1 1\n", 3, 7, {"'light'", "length 1e-30", "too short"}},
    {"Hw2LightPositionOverflows", header + "light 1e30 0 0 1e-30 1 1 1 1\n", 3, 16,
     {"'light' position (x y z) / w is beyond the 32-bit float range", "expected w farther from 0"}},
    {"SpotZeroDirection", header + "spot 0 0 0 0 0 0 45 1 1 1 1\n", 3, 12,
     {"'spot' direction is zero, expected a nonzero vector along the beam"}},
    {"SpotDirectionTooShort", header + "spot 0 0 0 0 0 1e-25 45 1 1 1 1\n", 3, 12, {"'spot' direction", "too short"}},
    {"SpotCutoffOver90", header + "spot 0 0 0 0 0 -1 95 1 1 1 1\n", 3, 19, {"cutoff", "'95'"}},
    {"PointPositionOverflowsUnderTransform", header + "scale 1e17 1e17 1e17\npoint 1e30 0 0 1 1 1\n", 4, 7,
     {"'point' position under the current transform is beyond the 32-bit float range"}},

    // --- camera: from == at and |at - from| at atx, up vector at upx, fovy at fovy -------
    {"CameraUpZero", "size 100 100\ncamera 0 0 5 0 0 0 0 0 0 45\n", 2, 20,
     {"'camera' up vector is zero, expected a direction that is not parallel to the view direction"}},
    {"CameraUpParallelToView", "size 100 100\ncamera 0 0 5 0 0 0 0 0 1 45\n", 2, 20,
     {"'camera' up vector is parallel to the view direction (at - from)", "expected an up vector at an angle to it"}},
    {"CameraUpAntiParallelToView", "size 100 100\ncamera 0 0 5 0 0 0 0 0 -3 45\n", 2, 20, {"up", "parallel"}},
    // sin(angle) = 1e-7, below the 1e-6 where float rounding would pick the roll.
    {"CameraUpNearlyParallelToView", "size 100 100\ncamera 0 0 5 0 0 0 0 1e-7 1 45\n", 2, 20, {"up", "parallel"}},
    {"CameraUpTooShort", "size 100 100\ncamera 0 0 5 0 0 0 0 1e-20 0 45\n", 2, 20,
     {"'camera' up vector has length 1e-20, too short to normalize in 32-bit float"}},
    {"CameraFovyZero", "size 100 100\ncamera 0 0 5 0 0 0 0 1 0 0\n", 2, 26, {"fovy", "'0'"}},
    {"CameraFovyNegative", "size 100 100\ncamera 0 0 5 0 0 0 0 1 0 -10\n", 2, 26,
     {"'camera' fovy must be between 0 and 180 degrees (exclusive), got '-10'"}},
    {"CameraFovy180", "size 100 100\ncamera 0 0 5 0 0 0 0 1 0 180\n", 2, 26, {"fovy", "'180'"}},
    {"CameraFovyOver180", "size 100 100\ncamera 0 0 5 0 0 0 0 1 0 270\n", 2, 26, {"fovy", "'270'"}},
    // In (0, 180), but 1/tan(fovy/2) overflows float: found once the projection is built.
    {"CameraFovyTooSmallForFloat", "size 100 100\ncamera 0 0 5 0 0 0 0 1 0 1e-40\nsphere 0 0 0 1\n", 2, 26,
     {"'camera' fovy of 1e-40 degrees is so small that the 32-bit float projection overflows"}},
    {"CameraEyeIsCenter", "size 100 100\ncamera 1 2 3 1 2 3 0 1 0 45\n", 2, 14,
     {"'camera' from and at are the same point, expected a view direction (at - from) that is not zero"}},
    {"CameraFromAndAtTooClose", "size 100 100\ncamera 0 0 1e-20 0 0 0 0 1 0 45\n", 2, 18,
     {"'camera' from and at are 1e-20 apart, too close for a 32-bit float view direction"}},
    {"CameraFromAndAtTooFar", "size 100 100\ncamera 0 0 1e30 0 0 0 0 1 0 45\n", 2, 17, {"1e30 apart, too far"}},
    {"NoCameraAtAll", "size 100 100\nsphere 0 0 0 1\n", 3, 1, {"'camera'"}},

    // --- transforms that float cannot carry -----------------------------------------
    {"ScaleByZeroFactor", header + "scale 1 1 0\n", 3, 11,
     {"'scale' by 0 makes the transform singular", "NaN", "expected a nonzero factor"}},
    {"ScaleRoundsToZero", header + "scale 1 1e-50 1\n", 3, 9, {"'scale' by '1e-50' (0 as a 32-bit float)", "singular"}},
    {"ScaleAccumulatesToNearlySingular", header + "scale 1e-10 1e-10 1e-10\nscale 1 1e-10 1\n", 4, 9,
     {"'scale' makes the current transform nearly singular", "normal matrix would overflow"}},
    {"ScaleAccumulatesBeyondFloat", header + "scale 1e10 1 1\nscale 1e9 1 1\n", 4, 7,
     {"'scale' makes the current transform stretch by more than 1e18"}},
    {"TranslateBeyondFloat", header + "translate 3e38 0 0\ntranslate 0 0 1\ntranslate 1e38 0 0\n", 5, 11,
     {"'translate' moves the current transform's origin beyond the 32-bit float range"}},

    // --- objects whose eye-space geometry float cannot carry (found after the last line)
    {"ObjectBeyondFloatInEyeSpace", header + "translate 3e38 0 0\nsphere 0 0 0 1e38\n", 4, 1,
     {"this sphere object lies beyond the 32-bit float range in eye space"}},
    {"ObjectTooDeepForProjection", header + "sphere 0 0 -1e25 1\n", 3, 1,
     {"this sphere object reaches 1e25 deep", "expected depths below 1e19"}},

    // --- objects and shadecheck's own commands --------------------------------------
    {"SphereNegativeRadius", header + "sphere 0 0 0 -1\n", 3, 14, {"'sphere'", "greater than 0"}},
    {"ObjFileMissing", header + "obj no_such_mesh.obj\n", 3, 5, {"no_such_mesh.obj"}},
    {"ShadingUnknownMode", header + "shading wobbly\n", 3, 9, {"'wobbly'", "phong"}},
    {"TessellationZero", header + "tessellation 0\n", 3, 14, {"'tessellation'", "'0'"}},
    {"MaxdepthZero", header + "maxdepth 0\n", 3, 10, {"'maxdepth'", "'0'"}},
    // A bad metric, operator or bound is verify's error at its word (tests/test_verify.cpp).
    {"ExpectMissingBound", header + "expect phong interior.max <=\n", 3, 30, {"'expect' takes 4 arguments (MODE METRIC OP VALUE), got 3"}},
    {"ExpectBadMode", header + "expect shiny interior.max <= 1\n", 3, 8, {"'shiny'", "gouraud"}},
    {"ShadowsMaybe", header + "shadows maybe\n", 3, 9, {"'maybe'", "on or off"}},
    {"EmptyFile", "", 1, 1, {"'size"}},
};
// clang-format on

std::string caseName(const ::testing::TestParamInfo<ErrorCase>& info) { return info.param.name; }

class ParserErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ParserErrors, LocatedWithMessage) {
    const ErrorCase& c = GetParam();
    expectSceneError(c.text, c.line, c.column, c.mustContain);
}

// CRLF line ends separate lines and tokens only: same line, same column.
TEST_P(ParserErrors, SameLocationWithCrlf) {
    const ErrorCase& c = GetParam();
    expectSceneError(replaceAll(c.text, '\n', "\r\n"), c.line, c.column, c.mustContain);
}

// A tab is one column: replacing each space by a tab moves no column.
TEST_P(ParserErrors, SameLocationWithTabs) {
    const ErrorCase& c = GetParam();
    expectSceneError(replaceAll(c.text, ' ', "\t"), c.line, c.column, c.mustContain);
}

INSTANTIATE_TEST_SUITE_P(Malformed, ParserErrors, ::testing::ValuesIn(errorCases), caseName);

TEST(ParserErrorColumns, BadNumberPointsAtItsToken) {
    // t-r-a-n-s-l-a-t-e is columns 1..9, '1' is 11, 'x' is 13.
    expectSceneError(header + "translate 1 x 3\n", 3, 13, {"'x'"});
}

TEST(ParserErrorColumns, LeadingTabIsOneColumn) {
    // tab 1, translate 2..10, '1' 12, 'x' 14 (a tab expanded to 8 columns would give 21).
    expectSceneError(header + "\ttranslate 1 x 3\n", 3, 14, {"'x'"});
    // Tabs between tokens too: tab translate(2..10) tab(11) 1(12) tab(13) x(14).
    expectSceneError(header + "\ttranslate\t1\tx 3\n", 3, 14, {"'x'"});
}

TEST(ParserErrorColumns, TrailingCommentDoesNotMoveTheMissingArgument) {
    expectSceneError(header + "point 1 2 3 1 1   # five numbers\n", 3, 17, {"got 5"});
}

TEST(ParserErrorColumns, CrlfErrorOnLaterLineMatchesLf) {
    const std::string lf = header + "sphere 0 0 0 1\n\n# comment\ntranslate 1 2 x\n";
    expectSceneError(lf, 6, 15, {"'x'"});
    expectSceneError(replaceAll(lf, '\n', "\r\n"), 6, 15, {"'x'"});
}

// A `--dialect` does not make a malformed `dialect` line acceptable.
TEST(ParserErrorDialect, BadDialectWordRejectedEvenWithCommandLineDialect) {
    ParseOptions options;
    options.dialect = Dialect::hw3;
    expectSceneError("dialect hw4\n" + header, 1, 9, {"'hw4'"}, options);
}

// With `--dialect hw3`, a hw2 command is a conflict at its own line.
TEST(ParserErrorDialect, CommandLineDialectConflictsWithHw2Command) {
    ParseOptions options;
    options.dialect = Dialect::hw3;
    expectSceneError(header + "sphere 1\n", 3, 1, {"'sphere size'", "mix"}, options);
}

// The error reported is the first one in the file, as a compiler's would be: fixing it
// and re-running should not jump backwards.
TEST(ParserErrorOrder, EarliestErrorIsReported) {
    expectSceneError(header + "translate 1 x 3\nlight 1 1 1 0 1 1 1 1\npoint 0 0 0 1 1 1\n", 3, 13, {"'x'"});
    // And the other way round: the conflict comes first, the bad number after it.
    expectSceneError(header + "light 1 1 1 0 1 1 1 1\npoint 0 0 0 1 1 1\ntranslate 1 x 3\n", 4, 1, {"mix"});
    // A missing `size` at line 1 comes before a later conflict.
    expectSceneError("camera 0 0 5 0 0 0 0 1 0 45\nlight 1 1 1 0 1 1 1 1\npoint 0 0 0 1 1 1\n", 1, 1, {"'size'"});
}

// The eye-space checks run after the last line (the camera may come last), yet report
// the earliest line too. A camera at x = 3e38 puts anything at x = -1e38 at -4e38.
TEST(ParserErrorOrder, EarliestOfTheChecksAfterTheLastLineIsReported) {
    const std::string farCamera = "size 100 100\ncamera 3e38 0 0 3e38 0 -1 0 1 0 45\n";
    expectSceneError(farCamera + "point -1e38 0 0 1 1 1\nsphere -1e38 0 0 1\n", 3, 1,
                     {"this point light lies beyond the 32-bit float range in eye space"});
    expectSceneError(farCamera + "sphere -1e38 0 0 1\npoint -1e38 0 0 1 1 1\n", 3, 1,
                     {"this sphere object lies beyond the 32-bit float range in eye space"});
}

// A misspelt first command is an unknown command, not a misplaced one.
TEST(ParserErrorOrder, UnknownFirstCommandIsCalledUnknown) {
    expectSceneError("sise 100 100\ncamera 0 0 5 0 0 0 0 1 0 45\n", 1, 1, {"unknown command", "'sise'"});
}

// Sanity: the number forms the contract allows parse (the rest is in test_scene_semantics).
TEST(ParserErrorSanity, AllowedNumberFormsParse) {
    const std::string text = header + "vertex +1 -1 .5\nvertex 1e-3 -0 1.\nvertex 0 +.25 -2E+1\ntri 0 1 2\n";
    EXPECT_NO_THROW(parse(text));
    EXPECT_NO_THROW(parse(replaceAll(text, '\n', "\r\n")));
}

// --- the legal side of the float-range rules: extreme but usable inputs parse, and give
// finite unit vectors where the engines expect them ---------------------------------

bool isUnit(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::abs(glm::length(v) - 1.0f) < 1e-6f;
}

// c0 = 0 is physical inverse-linear or inverse-square falloff: legal. Only at d = 0 (a
// light exactly on a surface point) is it singular, and that is the shading formula's case.
TEST(ParserFloatRange, AttenuationWithZeroC0IsLegal) {
    Scene scene = parse(header + "attenuation 0 0 1\npoint 0 0 0 1 1 1\nattenuation 0 0.5 0\npoint 1 0 0 1 1 1\n");
    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_EQ(scene.lights[0].attenuation, glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(scene.lights[1].attenuation, glm::vec3(0.0f, 0.5f, 0.0f));
    EXPECT_TRUE(scene.effects.attenuation);
    // The smallest c0 whose reciprocal float holds is accepted.
    EXPECT_NO_THROW(parse(header + "attenuation 3e-39 0 0\npoint 0 0 0 1 1 1\n"));
}

TEST(ParserFloatRange, DirectionsNearTheLengthLimitsNormalize) {
    Scene scene = parse(header + "directional 2e-18 0 0 1 1 1\ndirectional 0 5e17 0 1 1 1\n"
                                 "spot 0 0 0 0 0 -2e-18 30 1 1 1 1\n");
    ASSERT_EQ(scene.lights.size(), 3u);
    for (const Light& light : scene.lights) EXPECT_TRUE(isUnit(light.direction)) << light;
    Scene hw2 = parse(header + "light 0 0 5e17 0 1 1 1 1\nlight 2e-18 0 0 0 1 1 1 1\n");
    for (const Light& light : hw2.lights) EXPECT_TRUE(isUnit(light.direction)) << light;
}

TEST(ParserFloatRange, TinyAndHugeTrianglesAndNormalsGetUnitNormals) {
    // The float cross product of 1e-20 edges underflows, of 1e15 edges overflows its
    // square; vertex normals of 1e-30 and 1e30 likewise. All still have a direction.
    Scene scene = parse(header + "vertex 0 0 0\nvertex 1e-20 0 0\nvertex 0 1e-20 0\ntri 0 1 2\n"
                                 "vertex 0 0 -1e15\nvertex 1e15 0 -1e15\nvertex 0 1e15 -1e15\ntri 3 4 5\n"
                                 "vertexnormal 0 0 0 1e-30 0 0\nvertexnormal 1 0 0 0 1e30 0\n"
                                 "vertexnormal 0 1 0 0 0 0\ntrinormal 0 1 2\n");
    ASSERT_EQ(scene.objects.size(), 1u);
    const std::vector<glm::vec3>& normals = scene.objects[0].mesh.normals;
    ASSERT_EQ(normals.size(), 9u);
    for (glm::vec3 n : normals) EXPECT_TRUE(isUnit(n)) << n.x << " " << n.y << " " << n.z;
    EXPECT_EQ(normals[0], glm::vec3(0.0f, 0.0f, 1.0f));  // face normal of the tiny triangle
    EXPECT_EQ(normals[6], glm::vec3(1.0f, 0.0f, 0.0f));  // 1e-30 normal: normalized, not dropped
    EXPECT_EQ(normals[7], glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(normals[8], glm::vec3(0.0f, 0.0f, 1.0f));  // a zero normal falls back to the face's
}

TEST(ParserFloatRange, TransformsWithinTheStretchLimitParse) {
    // 1e-9 and then 1e9 on another axis: each step shrinks or stretches by less than 1e18.
    Scene scene = parse(header + "scale 1e-9 1 1\nscale 1 1e9 1\nrotate 1e-30 0 0 90\nsphere 0 0 0 1\n");
    ASSERT_EQ(scene.objects.size(), 1u);
    const glm::mat4& model = scene.objects[0].model;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(model[c][r])) << c << "," << r;
    }
    EXPECT_FLOAT_EQ(model[0][0], 1e-9f);
}

TEST(ParserFloatRange, UpVectorJustOutsideTheParallelLimitParses) {
    // sin(angle) = 1e-5: above the 1e-6 limit, so the view is a proper rotation.
    Scene scene = parse("size 100 100\ncamera 0 0 5 0 0 0 0 1e-5 1 45\nsphere 0 0 0 1\n");
    glm::mat3 rotation(scene.camera.view);
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(isUnit(rotation[c])) << c;
    EXPECT_NEAR(glm::determinant(rotation), 1.0f, 1e-5f);
}

}  // namespace
}  // namespace shadecheck::scenes
