#include "raster/program_cache.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "image/sha256.h"
#include "raster/gl.h"

namespace shadecheck::raster {
namespace {

namespace fs = std::filesystem;

// An entry: this magic, the binary's format (GLenum) and its bytes.
constexpr char magic[8] = {'s', 'c', 'p', 'r', 'o', 'g', '1', '\n'};

std::string glString(GLenum name) {
    const auto* text = reinterpret_cast<const char*>(glGetString(name));
    return text ? text : "";
}

}  // namespace

std::optional<fs::path> ProgramCache::directoryFromEnvironment() {
    if (const char* dir = std::getenv("SHADECHECK_CACHE_DIR")) {
        if (*dir == '\0') return std::nullopt;
        return fs::path(dir);
    }
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "shadecheck";
    if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "shadecheck";
    return std::nullopt;
}

ProgramCache::ProgramCache(std::optional<fs::path> directory) {
    if (!directory) return;
    GLint formats = 0;
    glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &formats);
    if (formats <= 0) return;
    folder = *directory / "programs";
    driver = glString(GL_RENDERER) + '\0' + glString(GL_VERSION);
}

fs::path ProgramCache::entryPath(const StageSources& sources) const {
    image::Sha256 hash;
    for (const std::string& part : {driver, sources.vertex.text(), sources.fragment.text()}) {
        hash.update(part);
        hash.update(std::string_view("\0", 1));  // so that no two splits of the texts collide
    }
    return *folder / (image::toHex(hash.digest()) + ".bin");
}

GlObject ProgramCache::load(const StageSources& sources) {
    if (!folder) return {};
    const fs::path path = entryPath(sources);
    std::error_code error;
    const std::uintmax_t size = fs::file_size(path, error);
    if (error || size > maxEntryBytes) return {};
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    char head[sizeof magic];
    std::uint32_t format = 0;
    in.read(head, sizeof head);
    in.read(reinterpret_cast<char*>(&format), sizeof format);
    if (!in || std::memcmp(head, magic, sizeof magic) != 0) return {};
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (bytes.empty()) return {};
    GlObject program = GlObject::create(GlKind::program);
    glProgramBinary(program.get(), format, bytes.data(), static_cast<GLsizei>(bytes.size()));
    GLint linked = GL_FALSE;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &linked);
    // A refused binary (another driver build, a damaged file) sets GL_INVALID_ENUM or
    // leaves the program unlinked; either way it is built from its texts instead.
    while (glGetError() != GL_NO_ERROR) {
        linked = GL_FALSE;
    }
    if (linked != GL_TRUE) return {};
    ++loaded;
    return program;
}

void ProgramCache::store(unsigned int program, const StageSources& sources) {
    if (!folder) return;
    GLint length = 0;
    glGetProgramiv(program, GL_PROGRAM_BINARY_LENGTH, &length);
    if (length <= 0 || static_cast<std::size_t>(length) > maxEntryBytes) return;
    std::vector<char> bytes(static_cast<std::size_t>(length));
    GLenum format = 0;
    GLsizei written = 0;
    glGetProgramBinary(program, length, &written, &format, bytes.data());
    if (glGetError() != GL_NO_ERROR || written <= 0) return;

    std::error_code error;
    fs::create_directories(*folder, error);
    if (error) return;
    std::size_t entries = 0;
    for (fs::directory_iterator it(*folder, error), end; !error && it != end; it.increment(error)) {
        if (++entries >= maxEntries) return;
    }
    // Written under a name of this process's, then renamed: a reader sees a whole entry
    // or none, whichever processes build the same program at once.
    const fs::path path = entryPath(sources);
    const fs::path partial = path.string() + "." + std::to_string(::getpid()) + ".partial";
    {
        std::ofstream out(partial, std::ios::binary | std::ios::trunc);
        const std::uint32_t formatField = format;
        out.write(magic, sizeof magic);
        out.write(reinterpret_cast<const char*>(&formatField), sizeof formatField);
        out.write(bytes.data(), written);
        if (!out) {
            out.close();
            fs::remove(partial, error);
            return;
        }
    }
    fs::rename(partial, path, error);
    if (error) fs::remove(partial, error);
}

}  // namespace shadecheck::raster
