// libFuzzer target: any bytes as a scene file. A SceneError is the documented answer to
// bad input; any other exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scenes/parser.h"
#include "scenes/scene_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        // `obj` lines resolve against a folder that does not exist: the OBJ reader has a
        // target of its own.
        shadecheck::scenes::parseSceneText(text, "fuzz.scene", "/nonexistent-shadecheck-fuzz");
    } catch (const shadecheck::scenes::SceneError&) {
    }
    return 0;
}
