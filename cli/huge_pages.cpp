#include "cli/huge_pages.h"

#include <cstdlib>
#include <string>
#include <string_view>

#if defined(__linux__)
#include <unistd.h>
#endif

#include "image/provenance.h"

namespace shadecheck::cli {

namespace {

constexpr std::string_view hugePagesTunable = "glibc.malloc.hugetlb=1";

// AddressSanitizer brings its own malloc, which the tunable does not reach.
constexpr bool sanitized() {
#if defined(__SANITIZE_ADDRESS__)
    return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    return true;
#else
    return false;
#endif
#else
    return false;
#endif
}

bool rendersFrames(std::string_view command) {
    for (std::string_view rendering : {"verify", "render", "mutate", "sweep", "report"}) {
        if (command == rendering) return true;
    }
    return false;
}

std::string_view environment(const char* name) {
    const char* value = std::getenv(name);
    return value == nullptr ? std::string_view{} : std::string_view{value};
}

}  // namespace

void restartOnHugePagesIfUseful(int argc, char** argv) {
#if defined(__linux__) && defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 35))
    if (sanitized() || argc < 2 || !rendersFrames(argv[1])) return;
    if (environment("SHADECHECK_HUGE_PAGES") == "0") return;
    const char* given = std::getenv("GLIBC_TUNABLES");
    const std::string previous = given == nullptr ? "" : given;
    if (previous.find("glibc.malloc.hugetlb") != std::string::npos) return;  // set already: by us, or the user
    if (environment("LD_PRELOAD").find("vgpreload") != std::string_view::npos) return;  // valgrind's core
    if (image::transparentHugePages() != "madvise") return;  // "always" needs no advice, "never" takes none
    const std::string added = previous.empty() ? std::string(hugePagesTunable)
                                               : previous + ':' + std::string(hugePagesTunable);
    if (::setenv("GLIBC_TUNABLES", added.c_str(), 1) != 0) return;
    ::execv("/proc/self/exe", argv);
    // Still here: the program could not be started again; go on with the environment as it was.
    if (given != nullptr) ::setenv("GLIBC_TUNABLES", previous.c_str(), 1);
    else ::unsetenv("GLIBC_TUNABLES");
#else
    (void)argc;
    (void)argv;
#endif
}

}  // namespace shadecheck::cli
