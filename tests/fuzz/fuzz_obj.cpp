// libFuzzer target: any bytes as an OBJ file. ObjError (or a SceneError naming the
// file) is the documented answer to bad input; anything else is a bug.
#include <cstddef>
#include <cstdint>

#include "input_file.h"
#include "scenes/obj_loader.h"
#include "scenes/scene_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto path = shadecheck::fuzz::writeInput(data, size, ".obj");
    try {
        shadecheck::scenes::loadObj(path);
    } catch (const shadecheck::scenes::ObjError&) {
    } catch (const shadecheck::scenes::SceneError&) {
    }
    return 0;
}
