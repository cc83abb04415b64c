// Tests of image::OutputSet (image/output_set.h): paths refused before any work, files
// staged and moved into place together, nothing left behind by a command that stops.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "image/atomic_file.h"
#include "image/image_error.h"
#include "image/output_set.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace shadecheck::image {
namespace {

namespace fs = std::filesystem;
using test_support::readWholeFile;
using test_support::TempDir;

// The message of the FileError fn throws; fails the test if it throws nothing.
template <typename Fn>
std::string fileErrorOf(Fn fn) {
    try {
        fn();
    } catch (const FileError& error) {
        return error.what();
    }
    ADD_FAILURE() << "no FileError thrown";
    return "";
}

std::size_t entries(const fs::path& folder) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++n;
    return n;
}

TEST(OutputSet, RefusesWhatCannotBeWrittenNamingThePathAndWhy) {
    TempDir dir("output-set");
    const std::string file = dir.write("file", "x");
    OutputSet outputs;
    EXPECT_EQ(fileErrorOf([&] { outputs.check(dir.file("missing/a.json")); }),
              dir.file("missing/a.json") + ": cannot write: " + dir.file("missing") + " does not exist");
    EXPECT_EQ(fileErrorOf([&] { outputs.check(file + "/a.json"); }),
              file + "/a.json: cannot write: " + file + " is not a directory");
    EXPECT_EQ(fileErrorOf([&] { outputs.check(dir.path); }), dir.path.string() + ": cannot write: is a directory");
    EXPECT_NE(fileErrorOf([&] { outputs.check(dir.file("sub/")); }).find("not a file name"), std::string::npos);
    // A folder to be made needs a parent that exists.
    EXPECT_NO_THROW(outputs.check(dir.file("new/index.html"), true));
    EXPECT_NE(fileErrorOf([&] { outputs.check(dir.file("a/b/index.html"), true); }).find(dir.file("a") + " does not exist"),
              std::string::npos);
    if (::geteuid() != 0) {  // root writes into a read-only folder all the same
        const fs::path locked = dir.path / "locked";
        fs::create_directory(locked);
        fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
        EXPECT_NE(fileErrorOf([&] { outputs.check(locked / "a.json"); }).find("is not writable"), std::string::npos);
        fs::permissions(locked, fs::perms::owner_all);
    }
    EXPECT_EQ(entries(dir.path), 1u) << "checks create nothing";
}

TEST(OutputSet, TheSameFileForTwoOutputsIsRefused) {
    TempDir dir("output-set");
    OutputSet outputs;
    outputs.check(dir.file("v.json"));
    outputs.check("");  // an option not given
    EXPECT_NE(fileErrorOf([&] { outputs.check(dir.path / "." / "v.json"); }).find("named for two outputs"),
              std::string::npos);
}

TEST(OutputSet, FilesAppearOnlyOnCommit) {
    TempDir dir("output-set");
    OutputSet outputs;
    outputs.write(dir.file("a.txt"), [](const fs::path& file) { writeTextFileAtomically(file, "alpha"); });
    outputs.write(dir.file("report/index.html"), [](const fs::path& file) { writeTextFileAtomically(file, "page"); },
                  true);
    EXPECT_FALSE(fs::exists(dir.file("a.txt")));
    EXPECT_FALSE(fs::exists(dir.file("report"))) << "the folder is made on commit";
    outputs.commit();
    EXPECT_EQ(readWholeFile(dir.file("a.txt")), "alpha");
    EXPECT_EQ(readWholeFile(dir.file("report/index.html")), "page");
    EXPECT_EQ(entries(dir.path), 2u) << "no temporary left";
}

TEST(OutputSet, AStoppedCommandLeavesEveryDestinationAsItWas) {
    TempDir dir("output-set");
    const std::string old = dir.write("old.json", "before");
    try {
        OutputSet outputs;
        outputs.write(old, [](const fs::path& file) { writeTextFileAtomically(file, "after"); });
        outputs.write(dir.file("new.png"), [](const fs::path& file) { writeTextFileAtomically(file, "png"); });
        throw std::runtime_error("the command stops here");
    } catch (const std::runtime_error&) {
    }
    EXPECT_EQ(readWholeFile(old), "before");
    EXPECT_FALSE(fs::exists(dir.file("new.png")));
    EXPECT_EQ(entries(dir.path), 1u) << "no temporary left";
}

TEST(OutputSet, AWritersErrorNamesTheDestinationNotTheTemporary) {
    TempDir dir("output-set");
    OutputSet outputs;
    const std::string message = fileErrorOf([&] {
        outputs.write(dir.file("h.png"), [](const fs::path& file) { throw ImageError(file, "disk full"); });
    });
    EXPECT_EQ(message, dir.file("h.png") + ": disk full");
    try {
        outputs.write(dir.file("h.png"), [](const fs::path& file) { throw ImageError(file, "disk full"); });
        FAIL() << "no error";
    } catch (const ImageError&) {  // the kind is kept
    }
    EXPECT_EQ(entries(dir.path), 0u);
}

}  // namespace
}  // namespace shadecheck::image
