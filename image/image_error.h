// A file that could not be read or written (FileError), and an image file's (ImageError):
// the path and the reason, one line.
#pragma once

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace shadecheck::image {

// what() reads "path/to/file.exr: not an OpenEXR file (bad magic number)", path first,
// so cli/ can print it as it is. Library messages (OpenEXR's can span lines) are
// folded onto one line so that an error stays one line on stderr and in CI logs.
class FileError : public std::runtime_error {
public:
    FileError(std::filesystem::path path, const std::string& reason)
        : std::runtime_error(path.string() + ": " + oneLine(reason)),
          filePath(std::move(path)), why(oneLine(reason)) {}

    const std::filesystem::path& path() const { return filePath; }
    const std::string& reason() const { return why; }

private:
    static std::string oneLine(std::string text) {
        std::replace(text.begin(), text.end(), '\n', ' ');
        std::replace(text.begin(), text.end(), '\r', ' ');
        return text;
    }

    std::filesystem::path filePath;
    std::string why;
};

// An image that could not be read or written: a missing or corrupt EXR, PNG or JPEG.
class ImageError : public FileError {
public:
    using FileError::FileError;
};

}  // namespace shadecheck::image
