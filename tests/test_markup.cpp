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

}  // namespace
}  // namespace shadecheck::report
