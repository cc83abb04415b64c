// Which render target holds which image/aov.h channel, and the copy into a Frame.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "image/aov.h"
#include "image/frame.h"
#include "raster/render_targets.h"

namespace shadecheck::raster {

// One RGBA32F render target: the fragment shader output that writes it and the
// channel each component goes to ("" = not used). Source of truth for the outputs of
// raster/shaders/surface.frag and baseline.frag (keep in sync): attachment i is
// `layout(location = i)`, checked at link time by checkOutputLocations().
struct AovTarget {
    std::string_view output;
    std::array<std::string_view, 4> channels;
};

namespace aov = image::aov;
inline constexpr std::array<AovTarget, 6> aovTargets = {{
    {"colorOut", {aov::color[0], aov::color[1], aov::color[2], aov::coverage}},
    {"ambientOut", {aov::ambient[0], aov::ambient[1], aov::ambient[2], ""}},
    {"diffuseOut", {aov::diffuse[0], aov::diffuse[1], aov::diffuse[2], aov::primitiveId}},
    {"specularOut", {aov::specular[0], aov::specular[1], aov::specular[2], aov::objectId}},
    {"normalOut", {aov::normal[0], aov::normal[1], aov::normal[2], ""}},
    {"positionOut", {aov::position[0], aov::position[1], aov::position[2], aov::depth}},
}};

// What each target is cleared to: image/aov.h's background, 0 everywhere except the
// ids, which are aov::noId.
std::array<glm::vec4, aovTargets.size()> aovBackground();

// Throws std::logic_error unless each output of aovTargets has its attachment's
// location in the linked program.
void checkOutputLocations(unsigned int program);

// Copies the render targets into frame's channels, flipping rows so that row 0 is
// the top (GL's row 0 is the bottom). staging is reused between calls.
void readAovTargets(const RenderTargets& targets, image::Frame& frame, ReadbackBuffer& staging);

}  // namespace shadecheck::raster
