// GL error checks that name the call that failed.
#pragma once

#include <string_view>

namespace shadecheck::raster {

// Throws std::runtime_error("GL error GL_INVALID_OPERATION after <call>") if the GL
// error flag is set, after clearing every pending error. Called after each stage (and
// after any call whose failure would otherwise go unnoticed), so an error names the
// stage it came from rather than surfacing later as a black image.
void checkGl(std::string_view call);

// "GL_INVALID_ENUM", ... or the number in hex for an unknown code.
std::string glErrorName(unsigned int code);

}  // namespace shadecheck::raster
