// Tests of raster/program_cache.h: programs loaded from the cache on disk render the
// bits of programs compiled from their texts, and a cache that is damaged, refused or
// cannot be written costs only the time it was meant to save.
#include "raster/program_cache.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "raster/raster_renderer.h"
#include "scenes/parser.h"
#include "support/frame_bytes.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using namespace shadecheck;
using scenes::ShadingMode;
using test_support::TempDir;

const fs::path kSource = SHADECHECK_SOURCE_DIR;

// SHADECHECK_CACHE_DIR for one test, as it was afterwards.
class CacheDirectory {
public:
    explicit CacheDirectory(const std::string& value) {
        if (const char* old = std::getenv("SHADECHECK_CACHE_DIR")) previous = old;
        ::setenv("SHADECHECK_CACHE_DIR", value.c_str(), 1);
    }
    ~CacheDirectory() {
        if (previous) ::setenv("SHADECHECK_CACHE_DIR", previous->c_str(), 1);
        else ::unsetenv("SHADECHECK_CACHE_DIR");
    }

private:
    std::optional<std::string> previous;
};

// Every channel of the lecture scene in every mode, as raw bytes, from a new renderer
// (whose programs are built or loaded anew); fromCache: how many it loaded.
std::string renderAll(std::size_t* fromCache = nullptr) {
    scenes::Scene scene = scenes::parseSceneFile(kSource / "scenes/catalog/lecture/mytest3.scene");
    scene.width = 80;
    scene.height = 60;
    raster::RasterRenderer renderer;
    std::string bytes;
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        bytes += test_support::frameBytes(renderer.render(scene, mode));
    }
    if (fromCache) *fromCache = renderer.programsFromCache();
    return bytes;
}

std::vector<fs::path> entries(const fs::path& folder) {
    std::vector<fs::path> found;
    if (!fs::exists(folder)) return found;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) found.push_back(entry.path());
    return found;
}

TEST(ProgramCache, LoadedProgramsRenderTheBitsOfCompiledOnes) {
    TempDir dir("program-cache");
    std::string compiled;
    {
        CacheDirectory off("");
        std::size_t loaded = 1;
        compiled = renderAll(&loaded);
        EXPECT_EQ(loaded, 0u);
    }
    CacheDirectory on(dir.path.string());
    std::size_t loaded = 1;
    EXPECT_TRUE(renderAll(&loaded) == compiled) << "the run that fills the cache";
    EXPECT_EQ(loaded, 0u);
    EXPECT_EQ(entries(dir.path / "programs").size(), 3u) << "one entry per mode's program";
    EXPECT_TRUE(renderAll(&loaded) == compiled) << "the run that loads from it";
    EXPECT_EQ(loaded, 3u);
}

// Each entry damaged one way: a wrong magic, a binary format the driver does not know
// (another driver's), a cut-off binary, an empty file. Each is a miss, rebuilt and
// written again.
TEST(ProgramCache, DamagedOrForeignEntriesAreBuiltFromTheirTexts) {
    TempDir dir("program-cache-damaged");
    CacheDirectory on(dir.path.string());
    const std::string compiled = renderAll();
    const std::vector<fs::path> written = entries(dir.path / "programs");
    ASSERT_EQ(written.size(), 3u);
    for (int damage = 0; damage < 4; ++damage) {
        SCOPED_TRACE("damage " + std::to_string(damage));
        for (const fs::path& entry : written) {
            std::ifstream in(entry, std::ios::binary);
            std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
            in.close();
            ASSERT_GT(bytes.size(), 64u);
            if (damage == 0) bytes[0] = 'X';
            if (damage == 1) bytes[8] ^= 0x5a;  // the format field
            if (damage == 2) bytes.resize(bytes.size() / 2);
            if (damage == 3) bytes.clear();
            std::ofstream(entry, std::ios::binary | std::ios::trunc) << bytes;
        }
        std::size_t loaded = 1;
        EXPECT_TRUE(renderAll(&loaded) == compiled);
        EXPECT_EQ(loaded, 0u);
        EXPECT_TRUE(renderAll(&loaded) == compiled) << "after the entries were written again";
        EXPECT_EQ(loaded, 3u);
    }
}

TEST(ProgramCache, AFolderThatCannotBeMadeIsNoCache) {
    TempDir dir("program-cache-blocked");
    const std::string file = dir.write("not-a-folder", "x");
    std::string compiled;
    {
        CacheDirectory off("");
        compiled = renderAll();
    }
    CacheDirectory blocked(file);  // programs/ would have to be inside a file
    std::size_t loaded = 1;
    EXPECT_TRUE(renderAll(&loaded) == compiled);
    EXPECT_TRUE(renderAll(&loaded) == compiled);
    EXPECT_EQ(loaded, 0u);
}

}  // namespace
