// A width x height image of named float channels (R, G, B, A, N.X, ...), row 0 at the top.
#pragma once

#include <cstddef>
#include <map>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "image/plane_allocator.h"

namespace shadecheck::image {

// Channel names follow OpenEXR's layer convention: the part before the last '.' is
// the layer ("specular.R" is channel R of layer "specular"); names without a '.'
// ("R", "A", "primID") belong to the unnamed base layer.
//
// Storage is planar: one contiguous row-major vector per channel, pixel (x, y) at
// index y * width + x, y counted from the top. Planar because engines and metrics
// work one channel at a time and OpenEXR slices map onto it without copying.
class Frame {
public:
    // Limits keep a corrupt or hostile file header from asking for gigabytes:
    // 16384 per side covers any render we make, 2^25 pixels is 128 MiB per channel.
    static constexpr int maxSide = 16384;
    static constexpr std::size_t maxPixels = std::size_t{1} << 25;

    // Throws std::invalid_argument unless 0 < width, height <= maxSide and
    // width * height <= maxPixels.
    Frame(int width, int height);

    int width() const { return w; }
    int height() const { return h; }
    std::size_t pixelCount() const { return static_cast<std::size_t>(w) * h; }

    // Adds a channel with every pixel set to fill and returns its pixels. Throws
    // std::invalid_argument if the name is empty or already present. The span stays
    // valid when more channels are added (each channel owns its own buffer).
    std::span<float> addChannel(std::string name, float fill = 0.0f);

    // addChannel for a writer that sets every pixel before anything reads one (a file
    // reader): the pixels start unspecified, and reading one before it is written is an
    // error. Why: filling first would be a pass over 33 MB per 4K plane for nothing.
    std::span<float> addChannelForOverwrite(std::string name);

    bool hasChannel(std::string_view name) const;

    // Throws std::out_of_range naming the missing channel and listing present ones.
    std::span<float> channel(std::string_view name);
    std::span<const float> channel(std::string_view name) const;

    // In the order the channels were added.
    const std::vector<std::string>& channelNames() const { return names; }

    // The value of one channel at column x, row y (row 0 at the top). Throws
    // std::out_of_range for a missing channel or a pixel outside the frame.
    float at(std::string_view channel, int x, int y) const;

    // Distinct named layers, sorted: {"N", "specular"} for R G B A N.X N.Y N.Z specular.R.
    // The base layer (names without a '.') is not listed.
    std::vector<std::string> layers() const;

    // Full names of the channels in a layer, in insertion order: layerChannels("N")
    // gives {"N.X", "N.Y", "N.Z"}; layerChannels("") gives the base layer's channels.
    std::vector<std::string> layerChannels(std::string_view layer) const;

    // Free-form string attributes (which effects were simulated, the scene file, ...),
    // stored in EXR headers as string attributes.
    std::map<std::string, std::string>& metadata() { return meta; }
    const std::map<std::string, std::string>& metadata() const { return meta; }

private:
    std::size_t indexOf(std::string_view name) const;  // throws std::out_of_range
    void checkNewName(const std::string& name) const;   // throws std::invalid_argument

    int w;
    int h;
    std::vector<std::string> names;
    // pixels[i] belongs to names[i]. Planes of a 4K frame are 33 MB each: PlaneAllocator
    // puts them on huge pages, which these VMs fault in faster than 4 KiB pages.
    std::vector<std::vector<float, PlaneAllocator<float>>> pixels;
    std::map<std::string, std::string> meta;
};

// The layer part of a channel name: "specular" for "specular.R", "" for "R".
std::string_view layerOf(std::string_view channelName);

// Prints "Frame 640x480 [R G B A N.X N.Y N.Z]", for test failure messages and logs.
std::ostream& operator<<(std::ostream& out, const Frame& frame);

}  // namespace shadecheck::image
