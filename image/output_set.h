// The files one command writes, all of them or none: checked before any work, staged
// under temporary names, renamed into place together at the end.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

namespace shadecheck::image {

// Throws FileError naming destination unless a file can be created there: a file name
// (not a folder) whose folder exists, is a folder and is writable. With makeFolder, the
// folder itself may be missing (it is made on commit); then its parent must be writable.
void checkWritable(const std::filesystem::path& destination, bool makeFolder = false);

// How a command writes its outputs (DESIGN.md: no partial output file, and a command
// that stops leaves none of its outputs behind): check() every path first, before any
// work; write() each file to a temporary beside its destination; commit() renames them
// all into place once the command has done its work. Destroyed without commit() (an
// exception on the way out), it removes every temporary, so each destination keeps
// what it held before the command ran.
class OutputSet {
public:
    OutputSet() = default;
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;
    ~OutputSet();

    // checkWritable(destination, makeFolder); an empty path (an option not given) is
    // skipped. Also throws FileError when two outputs name the same file: the second
    // would silently replace the first.
    void check(const std::filesystem::path& destination, bool makeFolder = false);

    // Calls writer with the temporary path to write destination's content to (writers
    // that write atomically themselves still do, onto that name). A FileError naming
    // the temporary is thrown again naming destination.
    void write(const std::filesystem::path& destination,
               const std::function<void(const std::filesystem::path& temporary)>& writer, bool makeFolder = false);

    // write() of a text (JSON, CSV, XML, SVG).
    void writeText(const std::filesystem::path& destination, std::string_view text);

    // Moves every written file onto its destination, in the order written, making the
    // folders asked for. Throws FileError if a rename fails (the files moved before it
    // stay; the rest are removed).
    void commit();

private:
    struct Staged {
        std::filesystem::path destination;
        std::filesystem::path temporary;
        bool makeFolder = false;
    };
    std::vector<std::filesystem::path> checked;  // absolute and normal, for the duplicate check
    std::vector<Staged> staged;
};

}  // namespace shadecheck::image
