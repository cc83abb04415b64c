// The channels a render carries (color, coverage and the AOV layers), named once for
// every engine and for compare/.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "image/frame.h"

namespace shadecheck::image::aov {

// The shaded color, linear: emission + ambient + sum of diffuse + sum of specular.
inline constexpr std::array<std::string_view, 3> color = {"R", "G", "B"};
// 1 where a surface covers the pixel centre, 0 on the background.
inline constexpr std::string_view coverage = "A";
// The shading terms, RGB each; they add up to the color.
inline constexpr std::array<std::string_view, 3> ambient = {"ambient.R", "ambient.G", "ambient.B"};  // ambient + emission
inline constexpr std::array<std::string_view, 3> diffuse = {"diffuse.R", "diffuse.G", "diffuse.B"};
inline constexpr std::array<std::string_view, 3> specular = {"specular.R", "specular.G", "specular.B"};
// Eye-space unit normal used for shading, and eye-space position.
inline constexpr std::array<std::string_view, 3> normal = {"N.X", "N.Y", "N.Z"};
inline constexpr std::array<std::string_view, 3> position = {"P.X", "P.Y", "P.Z"};
// Eye-space depth: the distance along the view axis, -P.Z.
inline constexpr std::string_view depth = "Z";
// The triangle's index within its object, and the object's id (Object::id). Stored as
// floats, exact up to 2^24.
inline constexpr std::string_view primitiveId = "primID";
inline constexpr std::string_view objectId = "objectID";

// Background pixels: A = 0, every other channel 0 except the ids, which are -1.
inline constexpr float noId = -1.0f;

// Frame metadata keys both engines fill.
inline constexpr std::string_view engineKey = "shadecheck:engine";    // "raster" or "trace"
inline constexpr std::string_view shadingKey = "shadecheck:shading";  // flat, gouraud, phong, exact
inline constexpr std::string_view effectsKey = "shadecheck:effects";  // simulated effects, comma-separated
inline constexpr std::string_view sceneKey = "shadecheck:scene";      // the scene file

// A width x height frame with every channel above, in this order, set to background.
Frame makeRenderFrame(int width, int height);

// How many channels makeRenderFrame adds, and so what a render frame holds per pixel:
// the memory budget (verify/memory_budget.h) counts frames with it.
inline constexpr std::size_t renderChannelCount =
    color.size() + 1 + ambient.size() + diffuse.size() + specular.size() + normal.size() + position.size() + 3;
inline constexpr std::size_t renderFrameBytesPerPixel = renderChannelCount * sizeof(float);

}  // namespace shadecheck::image::aov
