// The scene lexer: lines, tokens, columns and the number grammar.
#include <gtest/gtest.h>

#include "scenes/lexer.h"

namespace {

using namespace shadecheck::scenes;

TEST(Lexer, SplitsTokensWithOneBasedColumnsAndDropsComments) {
    auto lines = splitLines("# header\n\n  size 640 480   # trailing\r\n\tcamera 1\n#only\n");
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0].number, 3);
    ASSERT_EQ(lines[0].tokens.size(), 3u);
    EXPECT_EQ(lines[0].command(), "size");
    EXPECT_EQ(lines[0].tokens[0].column, 3);
    EXPECT_EQ(lines[0].tokens[1].column, 8);
    EXPECT_EQ(lines[0].tokens[2].text, "480");  // no '\r' left on the last token
    EXPECT_EQ(lines[0].endColumn(), 15);
    EXPECT_EQ(lines[1].number, 4);
    EXPECT_EQ(lines[1].tokens[0].column, 2);  // a tab is one column
    EXPECT_EQ(lines[1].argumentCount(), 1);
}

TEST(Lexer, LastLineWithoutNewlineIsRead) {
    auto lines = splitLines("size 1 1\ncamera");
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[1].command(), "camera");
    EXPECT_EQ(lastLineNumber("a\nb\n"), 3);
}

TEST(Lexer, DecimalsAcceptTheCourseSpellings) {
    struct Case { const char* text; double value; };
    for (Case c : {Case{"1", 1.0}, {"+1", 1.0}, {"-1", -1.0}, {".5", 0.5}, {"-.5", -0.5}, {"1.", 1.0},
                   {"1e-3", 1e-3}, {"+2.5E+2", 250.0}, {"-0", -0.0}, {"1e-400", 0.0}}) {
        double value = 42.0;
        EXPECT_EQ(parseDecimal(c.text, value), NumberError::none) << c.text;
        EXPECT_EQ(value, c.value) << c.text;
    }
}

TEST(Lexer, DecimalsRejectEverythingElse) {
    struct Case { const char* text; NumberError error; };
    for (Case c : {Case{"nan", NumberError::notFinite}, {"-inf", NumberError::notFinite},
                   {"Infinity", NumberError::notFinite}, {"NaN(1)", NumberError::notFinite},
                   {"1e999", NumberError::outOfRange}, {"-1e400", NumberError::outOfRange},
                   {"abc", NumberError::notANumber}, {"1.0f", NumberError::notANumber},
                   {"1..2", NumberError::notANumber}, {"--1", NumberError::notANumber},
                   {"+-1", NumberError::notANumber}, {"0x10", NumberError::notANumber},
                   {"1e", NumberError::notANumber}, {".", NumberError::notANumber},
                   {"", NumberError::notANumber}, {"1,5", NumberError::notANumber}}) {
        double value = 0.0;
        EXPECT_EQ(parseDecimal(c.text, value), c.error) << c.text;
    }
}

TEST(Lexer, IntegersAreDigitsOnly) {
    long long value = 0;
    EXPECT_EQ(parseInteger("+640", value), NumberError::none);
    EXPECT_EQ(value, 640);
    EXPECT_EQ(parseInteger("-3", value), NumberError::none);
    EXPECT_EQ(value, -3);
    EXPECT_EQ(parseInteger("640.5", value), NumberError::notANumber);
    EXPECT_EQ(parseInteger("6e2", value), NumberError::notANumber);
    EXPECT_EQ(parseInteger("+-3", value), NumberError::notANumber);
    EXPECT_EQ(parseInteger("99999999999999999999", value), NumberError::outOfRange);
}

}  // namespace
