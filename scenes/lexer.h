// Splits scene text into lines of whitespace-separated tokens, with their columns.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadecheck::scenes {

struct Token {
    std::string_view text;
    int column = 0;  // 1-based
};

// One non-blank line: tokens[0] is the command keyword. Comments are gone.
struct Line {
    int number = 0;  // 1-based
    std::vector<Token> tokens;

    std::string_view command() const { return tokens.front().text; }
    int argumentCount() const { return static_cast<int>(tokens.size()) - 1; }
    int endColumn() const;  // the column just past the last token
};

// '#' starts a comment; spaces, tabs and the '\r' of CRLF line ends separate tokens.
// The returned views point into `text`.
std::vector<Line> splitLines(std::string_view text);

// A finite decimal number: optional sign (including '+'), digits with an optional
// point ('.5', '1.'), optional exponent. No 'nan', 'inf', hex or trailing characters.
enum class NumberError { none, notANumber, notFinite, outOfRange };
NumberError parseDecimal(std::string_view text, double& value);
// An integer: optional sign and digits only.
NumberError parseInteger(std::string_view text, long long& value);

int lastLineNumber(std::string_view text);

// A token as error messages show it: 'text'.
std::string quoted(std::string_view text);

}  // namespace shadecheck::scenes
