#include "scenes/command_reader.h"

#include <cmath>
#include <limits>

namespace shadecheck::scenes {

void CommandReader::expectArguments(std::initializer_list<std::string_view> names, bool numeric) {
    parameters.assign(names.begin(), names.end());
    int wanted = static_cast<int>(parameters.size());
    int got = line.argumentCount();
    if (got == wanted) return;
    std::string list;
    for (std::string_view name : parameters) list += (list.empty() ? "" : " ") + std::string(name);
    std::string noun = numeric ? (wanted == 1 ? "number" : "numbers") : (wanted == 1 ? "argument" : "arguments");
    // Too few: point just past the last token, where the next one was expected.
    int column = got < wanted ? line.endColumn() + 1 : token(wanted).column;
    failAtColumn(column, quoted(line.command()) + " takes " + std::to_string(wanted) + " " + noun +
                             (wanted > 0 ? " (" + list + ")" : "") + ", got " + std::to_string(got));
}

double CommandReader::decimal(int index) const {
    double value = 0.0;
    switch (parseDecimal(word(index), value)) {
    case NumberError::none: return value;
    case NumberError::notFinite: failAt(index, describe(index) + " must be a finite number, got " + quotedWord(index));
    case NumberError::notANumber: failAt(index, describe(index) + " expects a number, got " + quotedWord(index));
    case NumberError::outOfRange: break;
    }
    failAt(index, describe(index) + " is out of range: " + quotedWord(index));
}

float CommandReader::number(int index) const {
    double value = decimal(index);
    if (std::abs(value) > std::numeric_limits<float>::max()) {
        failAt(index, describe(index) + " does not fit a 32-bit float: " + quotedWord(index));
    }
    return static_cast<float>(value);
}

float CommandReader::positive(int index) const {
    float value = number(index);
    if (!(value > 0.0f)) failAt(index, describe(index) + " must be greater than 0, got " + quotedWord(index));
    return value;
}

float CommandReader::nonNegative(int index) const {
    float value = number(index);
    if (value < 0.0f) failAt(index, describe(index) + " must not be negative, got " + quotedWord(index));
    return value;
}

long long CommandReader::integer(int index, long long lowest, long long highest) const {
    long long value = 0;
    NumberError error = parseInteger(word(index), value);
    if (error == NumberError::notANumber) {
        failAt(index, describe(index) + " expects an integer, got " + quotedWord(index));
    }
    if (error != NumberError::none || value < lowest || value > highest) {
        failAt(index, describe(index) + " must be between " + std::to_string(lowest) + " and " +
                          std::to_string(highest) + ", got " + quotedWord(index));
    }
    return value;
}

glm::vec3 CommandReader::vec3(int first) const { return {number(first), number(first + 1), number(first + 2)}; }

glm::vec3 CommandReader::color(int first) const {
    for (int i = first; i < first + 3; ++i) nonNegative(i);
    return vec3(first);
}

void CommandReader::failAt(int index, const std::string& message) const { throw SceneError(at(index), message); }

void CommandReader::failAtColumn(int column, const std::string& message) const {
    throw SceneError({file, line.number, column}, message);
}

std::string CommandReader::describe(int index) const {
    std::string name = index < static_cast<int>(parameters.size()) ? std::string(parameters[static_cast<std::size_t>(index)])
                                                                    : std::to_string(index + 1);
    return quoted(line.command()) + " " + name;
}

}  // namespace shadecheck::scenes
