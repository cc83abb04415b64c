// One scene command being read: its arity and typed arguments, each error located at
// the token it is about.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/lexer.h"
#include "scenes/scene_error.h"

namespace shadecheck::scenes {

// Arguments are numbered from 0; index -1 is the command keyword itself.
class CommandReader {
public:
    CommandReader(const Line& line, const std::string& file) : line(line), file(file) {}

    // Checks the argument count against the parameter names, e.g. {"x", "y", "z"}, which
    // later messages use. `numeric` only chooses between "numbers" and "arguments".
    void expectArguments(std::initializer_list<std::string_view> names, bool numeric = true);

    double decimal(int index) const;  // any finite number
    float number(int index) const;    // a finite number that fits a float
    float positive(int index) const;
    float nonNegative(int index) const;
    long long integer(int index, long long lowest, long long highest) const;
    glm::vec3 vec3(int first) const;
    glm::vec3 color(int first) const;  // three non-negative numbers
    std::string_view word(int index) const { return token(index).text; }
    std::string quotedWord(int index) const { return quoted(token(index).text); }

    SourceLocation at(int index) const { return {file, line.number, token(index).column}; }
    [[noreturn]] void failAt(int index, const std::string& message) const;

private:
    const Token& token(int index) const { return line.tokens.at(static_cast<std::size_t>(index + 1)); }
    [[noreturn]] void failAtColumn(int column, const std::string& message) const;
    std::string describe(int index) const;  // "'point' x"

    const Line& line;
    const std::string& file;
    std::vector<std::string_view> parameters;
};

}  // namespace shadecheck::scenes
