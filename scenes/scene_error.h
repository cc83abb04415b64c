// A user error in a scene file, located by file, line and column.
#pragma once

#include <stdexcept>
#include <string>

namespace shadecheck::scenes {

// Where something was written: 1-based line and column (column 0: the whole line or
// the end of the file). An empty file name means "not from a file".
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;

    std::string toString() const;  // "file:line:col"
};

// Thrown for anything wrong with a scene the user wrote; what() is the single line
// the command prints: "scene.test:12:9: 'point' takes 6 numbers (x y z r g b), got 5".
class SceneError : public std::runtime_error {
public:
    SceneError(SourceLocation location, const std::string& detail);

    SourceLocation location;
    std::string detail;  // the message without the location
};

}  // namespace shadecheck::scenes
