// A fresh folder for an end-to-end test's files, removed when the test ends.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace shadecheck::test_support {

// shadecheck-NAME-PID under the system temp directory: CTest runs each test in its own
// process, so tests running side by side never share one.
class TempDir {
public:
    explicit TempDir(const std::string& name)
        : path(std::filesystem::temp_directory_path() /
               ("shadecheck-" + name + "-" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TempDir() { std::filesystem::remove_all(path); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    // The path of a file in the folder, as the command line wants it.
    std::string file(const std::string& name) const { return (path / name).string(); }
    // Writes text to that file and returns its path.
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path / name) << text;
        return file(name);
    }

    std::filesystem::path path;
};

}  // namespace shadecheck::test_support
