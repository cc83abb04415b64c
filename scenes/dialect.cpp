#include "scenes/dialect.h"

namespace shadecheck::scenes {

namespace {

std::string dialectName(Dialect dialect) { return std::string(toString(dialect)); }

struct DialectMark {
    Dialect dialect;
    std::string what;  // how the line shows it, for messages
};

// Some commands exist in one course dialect only; `sphere` and the material colors
// belong to one or the other by their number of arguments.
std::optional<DialectMark> dialectMark(const Line& line) {
    std::string_view command = line.command();
    int count = line.argumentCount();
    for (std::string_view hw2 : {"light", "teapot", "cube"}) {
        if (command == hw2) return DialectMark{Dialect::hw2, quoted(command)};
    }
    for (std::string_view hw3 : {"directional", "point", "attenuation", "vertex", "tri", "vertexnormal",
                                 "trinormal", "maxdepth"}) {
        if (command == hw3) return DialectMark{Dialect::hw3, quoted(command)};
    }
    if (command == "sphere" && (count == 1 || count == 4)) {
        return DialectMark{count == 1 ? Dialect::hw2 : Dialect::hw3, count == 1 ? "'sphere size'" : "'sphere x y z r'"};
    }
    for (std::string_view color : {"ambient", "diffuse", "specular", "emission"}) {
        if (command == color && (count == 3 || count == 4)) {
            return DialectMark{count == 4 ? Dialect::hw2 : Dialect::hw3,
                               quoted(command) + " with " + std::to_string(count) + " numbers"};
        }
    }
    return std::nullopt;
}

}  // namespace

DialectDecision decideDialect(const std::vector<Line>& lines, std::optional<Dialect> commandLine) {
    if (commandLine) {
        return {*commandLine, DialectSource::commandLine, "set by --dialect " + dialectName(*commandLine)};
    }
    if (!lines.empty() && lines.front().command() == "dialect" && lines.front().argumentCount() == 1) {
        std::string_view word = lines.front().tokens[1].text;
        if (word == "hw2" || word == "hw3") {
            return {word == "hw2" ? Dialect::hw2 : Dialect::hw3, DialectSource::sceneCommand,
                    "set by 'dialect " + std::string(word) + "' at line " + std::to_string(lines.front().number)};
        }
    }
    for (const Line& line : lines) {
        if (auto mark = dialectMark(line)) {
            return {mark->dialect, DialectSource::detected, mark->what + " at line " + std::to_string(line.number)};
        }
    }
    return {};
}

void checkDialect(const Line& line, const DialectDecision& decision, const std::string& file) {
    auto mark = dialectMark(line);
    if (mark && mark->dialect != decision.dialect) {
        throw SceneError({file, line.number, line.tokens.front().column},
                         mark->what + " is " + dialectName(mark->dialect) + " syntax, but this scene is " +
                             dialectName(decision.dialect) + " (" + decision.reason +
                             "); a scene cannot mix the two dialects");
    }
}

}  // namespace shadecheck::scenes
