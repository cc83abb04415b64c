// libFuzzer target: any bytes as an image file (EXR, PNG or JPEG, told apart by magic
// number). ImageError is the documented answer to a bad file; anything else, including
// std::bad_alloc from a header that asks for absurd sizes, is a bug.
#include <cstddef>
#include <cstdint>

#include "image/image_error.h"
#include "image/png_io.h"
#include "input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto path = shadecheck::fuzz::writeInput(data, size, ".img");
    try {
        shadecheck::image::readImage(path);
    } catch (const shadecheck::image::ImageError&) {
    }
    return 0;
}
