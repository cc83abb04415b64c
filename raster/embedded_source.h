// A source file embedded into the binary at build time (see scripts/embed_text.cmake).
#pragma once

#include <string_view>

namespace shadecheck::raster {

struct EmbeddedSource {
    std::string_view path;  // relative to the source tree: "shading/blinn_phong.glsl"
    std::string_view text;  // the file's bytes, unchanged
};

}  // namespace shadecheck::raster
