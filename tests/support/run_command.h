// Runs a shell command for end-to-end tests and captures its exit code and output.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace shadecheck::test_support {

struct CommandResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

inline std::string readWholeFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// What the command wrote to stderr, without the summary LeakSanitizer appends at exit in
// sanitizer builds when a suppression was used (raster/lsan.supp: libOSMesa's own leak):
// that block is the sanitizer's, not the command's, and starts with a rule of dashes.
inline std::string withoutLeakSuppressionSummary(std::string err) {
    const std::string::size_type summary = err.find("-----------------------------------------------------\nSuppressions used:");
    if (summary != std::string::npos) err.erase(summary);
    return err;
}

// `command` is passed to /bin/sh; stderr is captured through a temporary file.
inline CommandResult runCommand(const std::string& command) {
    std::filesystem::path errPath = std::filesystem::temp_directory_path() /
                                    ("shadecheck-test-stderr-" + std::to_string(::getpid()));
    CommandResult result;
    FILE* pipe = ::popen((command + " 2>" + errPath.string()).c_str(), "r");
    if (!pipe) return result;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
    int status = ::pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.err = withoutLeakSuppressionSummary(readWholeFile(errPath));
    std::filesystem::remove(errPath);
    return result;
}

// CPU seconds (user and system) of the children waited for so far, with their own: the
// difference across a runCommand is what the command cost. For "refused before any
// work" checks: a loaded machine stretches the wall clock, not the work done.
inline double childrenCpuSeconds() {
    rusage usage{};
    ::getrusage(RUSAGE_CHILDREN, &usage);
    auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

}  // namespace shadecheck::test_support
