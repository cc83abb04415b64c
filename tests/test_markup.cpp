// Tests of escapeMarkup: text that stays valid in XML (JUnit, SVG) and in HTML.
#include "report/markup.h"

#include <string>

#include <gtest/gtest.h>

namespace shadecheck::report {
namespace {

TEST(Markup, TheFiveMarkupCharactersBecomeEntities) {
    EXPECT_EQ(escapeMarkup(R"(a<b & "c" > 'd')"),
              "a&lt;b &amp; &quot;c&quot; &gt; &apos;d&apos;");
    EXPECT_EQ(escapeMarkup("&amp;"), "&amp;amp;");  // escaped again, not left alone
}

TEST(Markup, ControlCharactersXmlForbidsBecomeQuestionMarks) {
    std::string text = "tab\tnewline\ncr\r";
    text += '\0';
    text += "bell\x07" "esc\x1b";
    EXPECT_EQ(escapeMarkup(text), "tab\tnewline\ncr\r?bell?esc?");
}

TEST(Markup, OtherBytesPassThrough) {
    EXPECT_EQ(escapeMarkup(""), "");
    EXPECT_EQ(escapeMarkup("n\xc2\xb7\xce\x94\xc2\xb2 = 0.5"), "n\xc2\xb7\xce\x94\xc2\xb2 = 0.5");  // UTF-8
}

// The document says encoding="UTF-8": a byte that is not well-formed UTF-8 would make
// it unreadable (xmllint: "Input is not proper UTF-8"), so each becomes U+FFFD.
TEST(Markup, BytesThatAreNotUtf8BecomeReplacementCharacters) {
    const std::string replacement = "\xef\xbf\xbd";
    EXPECT_EQ(escapeMarkup("fr\xffob"), "fr" + replacement + "ob");  // a Latin-1 byte
    EXPECT_EQ(escapeMarkup("\xc3"), replacement) << "a sequence cut short";
    EXPECT_EQ(escapeMarkup("\xc0\xaf"), replacement + replacement) << "an overlong '/'";
    EXPECT_EQ(escapeMarkup("\xed\xa0\x80"), replacement + replacement + replacement) << "a surrogate";
    EXPECT_EQ(escapeMarkup("\xf4\x90\x80\x80"), replacement + replacement + replacement + replacement)
        << "past U+10FFFF";
    EXPECT_EQ(escapeMarkup("\xef\xbf\xbe"), replacement) << "U+FFFE, not an XML character";
    EXPECT_EQ(escapeMarkup("\xf0\x9f\x99\x82<"), "\xf0\x9f\x99\x82&lt;") << "four bytes, kept";
}

}  // namespace
}  // namespace shadecheck::report
