// What produced a frame or a verdict: ordered key/value strings (README, "Provenance").
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shadecheck::image {

// Keys are dotted words ("gl.renderer", "scene.sha256"); the engines, verify/ and cli/
// each fill their part, and the writers in report/ print it without knowing what the
// keys mean. Ordered so that a record reads in the order it was assembled.
class Provenance {
public:
    // Replaces the value of an existing key in place; else appends.
    void set(std::string key, std::string value);
    // Sets each of other's entries, in its order.
    void append(const Provenance& other);
    // Null when the key is absent.
    const std::string* find(std::string_view key) const;
    const std::vector<std::pair<std::string, std::string>>& entries() const { return items; }
    bool empty() const { return items.empty(); }

private:
    std::vector<std::pair<std::string, std::string>> items;
};

// The prefix of a record's keys among a frame's metadata, and so in its EXR header:
// "provenance:gl.renderer".
inline constexpr std::string_view provenanceKeyPrefix = "provenance:";

// Adds each entry to metadata under provenanceKeyPrefix + key (Frame::metadata(), which
// writeExr stores as string attributes).
void addToMetadata(const Provenance& record, std::map<std::string, std::string>& metadata);

// The facts of this build and machine, the same for every frame a process makes:
// shadecheck.version and .commit (git, "-dirty" with uncommitted changes, "unknown"
// outside a checkout), build.compiler, build.type, build.flags, build.fp_flags (the
// floating-point ones among them), host.cpu (/proc/cpuinfo's model name),
// host.cpu_features (the vector extensions the CPU reports), host.threads (hardware
// threads), host.transparent_hugepage (below) and host.glibc_tunables (GLIBC_TUNABLES,
// "none" when unset). Computed once.
const Provenance& buildProvenance();

// The kernel's transparent huge page setting: "always", "madvise" or "never" (the
// bracketed word of /sys/kernel/mm/transparent_hugepage/enabled), "unknown" without it.
// It and what glibc's malloc was told change how much fresh memory costs
// (cli/huge_pages.h), so the record keeps both beside a run's timings.
std::string transparentHugePages();

}  // namespace shadecheck::image
