// Outputs checked first, staged under temporary names, renamed into place together.
#include "image/output_set.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>

#include <unistd.h>

#include "image/atomic_file.h"
#include "image/file_access.h"
#include "image/image_error.h"

namespace shadecheck::image {

namespace fs = std::filesystem;

namespace {

// The folder a destination's file goes in ("." for a bare file name).
fs::path folderOf(const fs::path& destination) {
    fs::path folder = destination.parent_path();
    return folder.empty() ? fs::path(".") : folder;
}

// Throws unless folder is an existing, writable folder. access() also answers EROFS
// for a read-only file system, which root's permissions do not override.
void checkFolder(const fs::path& destination, const fs::path& folder) {
    std::error_code error;
    const fs::file_status status = fs::status(folder, error);
    if (status.type() == fs::file_type::not_found) {
        throw FileError(destination, "cannot write: " + folder.string() + " does not exist");
    }
    if (error) throw FileError(destination, "cannot write: " + folder.string() + ": " + error.message());
    if (!fs::is_directory(status)) throw FileError(destination, "cannot write: " + folder.string() + " is not a directory");
    if (::access(folder.c_str(), W_OK | X_OK) != 0) {
        throw FileError(destination, "cannot write: " + folder.string() + " is not writable (" +
                                         std::strerror(errno) + ")");
    }
}

fs::path normalAbsolute(const fs::path& path) {
    std::error_code error;
    fs::path absolute = fs::absolute(path, error);
    return (error ? path : absolute).lexically_normal();
}

}  // namespace

void checkWritable(const fs::path& destination, bool makeFolder) {
    if (!destination.has_filename()) throw FileError(destination, "cannot write: not a file name");
    std::error_code error;
    if (fs::is_directory(destination, error)) throw FileError(destination, "cannot write: is a directory");
    const fs::path folder = folderOf(destination);
    if (makeFolder && !fs::exists(fs::symlink_status(folder, error))) {
        checkFolder(destination, folderOf(folder));
        return;
    }
    checkFolder(destination, folder);
}

OutputSet::~OutputSet() {
    for (const Staged& s : staged) detail::removeQuietly(s.temporary);
}

void OutputSet::check(const fs::path& destination, bool makeFolder) {
    if (destination.empty()) return;
    checkWritable(destination, makeFolder);
    const fs::path key = normalAbsolute(destination);
    if (std::find(checked.begin(), checked.end(), key) != checked.end()) {
        throw FileError(destination, "cannot write: named for two outputs, the second would replace the first");
    }
    checked.push_back(key);
}

void OutputSet::write(const fs::path& destination, const std::function<void(const fs::path& temporary)>& writer,
                      bool makeFolder) {
    checkWritable(destination, makeFolder);
    std::error_code error;
    const fs::path folder = folderOf(destination);
    // A folder made on commit: the temporary waits beside it, on the same file system.
    const bool folderMissing = makeFolder && !fs::exists(fs::symlink_status(folder, error));
    const fs::path temporary = detail::temporaryFor(destination, folderMissing ? folderOf(folder) : folder);
    // A writer that fails leaves nothing staged: its temporary is removed at once.
    auto unstage = [&] {
        detail::removeQuietly(temporary);
        staged.pop_back();
    };
    staged.push_back({destination, temporary, makeFolder});
    try {
        writer(temporary);
    } catch (const ImageError& failure) {
        unstage();
        if (failure.path() != temporary) throw;
        throw ImageError(destination, failure.reason());
    } catch (const FileError& failure) {
        unstage();
        if (failure.path() != temporary) throw;
        throw FileError(destination, failure.reason());
    } catch (...) {
        unstage();
        throw;
    }
}

void OutputSet::writeText(const fs::path& destination, std::string_view text) {
    write(destination, [text](const fs::path& file) { writeTextFileAtomically(file, text); });
}

void OutputSet::commit() {
    while (!staged.empty()) {
        const Staged s = staged.front();
        std::error_code error;
        if (s.makeFolder) fs::create_directory(folderOf(s.destination), error);
        if (!error) fs::rename(s.temporary, s.destination, error);
        if (error) throw FileError(s.destination, "cannot move the finished file into place: " + error.message());
        staged.erase(staged.begin());
    }
}

}  // namespace shadecheck::image
