// Checked file reads and atomic (temporary file, then rename) writes.
#include "image/file_access.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>

#include <unistd.h>

#include "image/atomic_file.h"
#include "image/image_error.h"
#include "image/output_set.h"

namespace shadecheck::image::detail {

namespace fs = std::filesystem;

namespace {

std::string errnoText() { return errno != 0 ? std::strerror(errno) : "unknown error"; }

}  // namespace

fs::path temporaryFor(const fs::path& destination, const fs::path& folder) {
    static std::atomic<unsigned> counter{0};
    fs::path temp = folder / destination.filename();
    temp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    return temp;
}

fs::path temporaryFor(const fs::path& destination) { return temporaryFor(destination, destination.parent_path()); }

void removeQuietly(const fs::path& path) {
    std::error_code ignored;
    fs::remove(path, ignored);
}

void checkInputFile(const fs::path& path) {
    std::error_code error;
    fs::file_status status = fs::status(path, error);
    if (status.type() == fs::file_type::not_found) throw ImageError(path, "no such file");
    if (error) throw ImageError(path, "cannot access: " + error.message());
    if (fs::is_directory(status)) throw ImageError(path, "is a directory, not an image file");
    if (!fs::is_regular_file(status)) throw ImageError(path, "not a regular file");
    std::uintmax_t size = fs::file_size(path, error);
    if (error) throw ImageError(path, "cannot access: " + error.message());
    if (size == 0) throw ImageError(path, "empty file");
}

std::vector<unsigned char> readFileBytes(const fs::path& path, std::size_t maxBytes) {
    checkInputFile(path);
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ImageError(path, "cannot open for reading: " + errnoText());
    std::error_code error;
    std::uintmax_t size = fs::file_size(path, error);
    if (error) throw ImageError(path, "cannot access: " + error.message());
    std::vector<unsigned char> bytes(
        static_cast<std::size_t>(std::min<std::uintmax_t>(size, maxBytes)));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (in.gcount() != static_cast<std::streamsize>(bytes.size())) {
        throw ImageError(path, "read failed: " + errnoText());
    }
    return bytes;
}

void writeAtomically(
    const fs::path& destination,
    const std::function<void(std::ofstream& out, const fs::path& tempPath)>& write) {
    try {
        writeFileAtomically(destination, write);
    } catch (const ImageError&) {
        throw;
    } catch (const FileError& error) {
        throw ImageError(error.path(), error.reason());
    }
}

}  // namespace shadecheck::image::detail

namespace shadecheck::image {

namespace fs = std::filesystem;
using detail::errnoText;
using detail::removeQuietly;
using detail::temporaryFor;

void writeFileAtomically(
    const fs::path& destination,
    const std::function<void(std::ofstream& out, const fs::path& tempPath)>& write) {
    checkWritable(destination);
    std::error_code error;
    fs::path temp = temporaryFor(destination);
    try {
        {
            errno = 0;
            std::ofstream out(temp, std::ios::binary | std::ios::trunc);
            if (!out) {
                throw FileError(destination, "cannot create temporary file " +
                                                  temp.filename().string() + ": " + errnoText());
            }
            write(out, temp);
            // Closing flushes the last buffer; a full disk often shows only here.
            out.close();
            if (out.fail()) throw FileError(destination, "cannot write: " + errnoText());
        }
        fs::rename(temp, destination, error);
        if (error) {
            throw FileError(destination,
                             "cannot move temporary file into place: " + error.message());
        }
    } catch (const FileError&) {
        removeQuietly(temp);
        throw;
    } catch (const std::exception& failure) {
        removeQuietly(temp);
        throw FileError(destination, std::string("cannot write: ") + failure.what());
    } catch (...) {
        removeQuietly(temp);
        throw;
    }
}

void writeTextFileAtomically(const fs::path& destination, std::string_view text) {
    writeFileAtomically(destination, [text](std::ofstream& out, const fs::path&) { out << text; });
}

}  // namespace shadecheck::image
