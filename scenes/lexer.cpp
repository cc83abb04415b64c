#include "scenes/lexer.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

namespace shadecheck::scenes {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// from_chars accepts neither a leading '+' nor (for our purposes) "inf"/"nan", so the
// grammar is checked here and from_chars only converts.
bool isDecimalSyntax(std::string_view s) {
    std::size_t i = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i < s.size() && isDigit(s[i])) ++i, ++digits;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && isDigit(s[i])) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        std::size_t exponentDigits = 0;
        while (i < s.size() && isDigit(s[i])) ++i, ++exponentDigits;
        if (exponentDigits == 0) return false;
    }
    return i == s.size();
}

bool looksNonFinite(std::string_view s) {
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
    std::string lower(s);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return lower == "nan" || lower == "inf" || lower == "infinity" || lower.starts_with("nan(");
}

std::string_view withoutPlus(std::string_view s) {
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);
    return s;
}

}  // namespace

int Line::endColumn() const {
    const Token& last = tokens.back();
    return last.column + static_cast<int>(last.text.size());
}

std::vector<Line> splitLines(std::string_view text) {
    std::vector<Line> lines;
    int number = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        ++number;
        std::string_view content = text.substr(start, end - start);
        if (std::size_t hash = content.find('#'); hash != std::string_view::npos) {
            content = content.substr(0, hash);
        }
        Line line{number, {}};
        std::size_t i = 0;
        while (i < content.size()) {
            while (i < content.size() && isSpace(content[i])) ++i;
            std::size_t begin = i;
            while (i < content.size() && !isSpace(content[i])) ++i;
            if (i > begin) {
                line.tokens.push_back({content.substr(begin, i - begin), static_cast<int>(begin) + 1});
            }
        }
        if (!line.tokens.empty()) lines.push_back(std::move(line));
        if (end == text.size()) break;
        start = end + 1;
    }
    return lines;
}

NumberError parseDecimal(std::string_view text, double& value) {
    if (!isDecimalSyntax(text)) {
        return looksNonFinite(text) ? NumberError::notFinite : NumberError::notANumber;
    }
    // strtod rather than from_chars: on ERANGE it tells overflow (HUGE_VAL) from
    // underflow (a value as good as zero, which is accepted). The syntax is already
    // checked, so its locale and prefix rules do not matter.
    std::string copy(text);
    errno = 0;
    value = std::strtod(copy.c_str(), nullptr);
    if (errno == ERANGE && std::abs(value) >= 1.0) return NumberError::outOfRange;
    return std::isfinite(value) ? NumberError::none : NumberError::outOfRange;
}

NumberError parseInteger(std::string_view text, long long& value) {
    std::string_view digits = withoutPlus(text);
    if (digits.size() != text.size() && (digits.starts_with('+') || digits.starts_with('-'))) {
        return NumberError::notANumber;
    }
    auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error == std::errc::result_out_of_range) return NumberError::outOfRange;
    if (error != std::errc() || end != digits.data() + digits.size() || digits.empty()) {
        return NumberError::notANumber;
    }
    return NumberError::none;
}

int lastLineNumber(std::string_view text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
}

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

}  // namespace shadecheck::scenes
