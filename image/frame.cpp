// A width x height image of named float channels, row 0 at the top.
#include "image/frame.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace shadecheck::image {

namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) {
        if (!text.empty()) text += ' ';
        text += name;
    }
    return text;
}

}  // namespace

Frame::Frame(int width, int height) : w(width), h(height) {
    // Checked side by side first so that width * height cannot overflow.
    if (width <= 0 || height <= 0 || width > maxSide || height > maxSide ||
        pixelCount() > maxPixels) {
        throw std::invalid_argument("frame size " + std::to_string(width) + "x" +
                                    std::to_string(height) + " is out of range (each side 1.." +
                                    std::to_string(maxSide) + ", at most " +
                                    std::to_string(maxPixels) + " pixels)");
    }
}

void Frame::checkNewName(const std::string& name) const {
    if (name.empty()) throw std::invalid_argument("channel name is empty");
    if (hasChannel(name)) throw std::invalid_argument("channel '" + name + "' already exists");
}

std::span<float> Frame::addChannel(std::string name, float fill) {
    checkNewName(name);
    names.reserve(names.size() + 1);  // so that nothing throws once the plane is in
    pixels.emplace_back(pixelCount(), fill);
    names.push_back(std::move(name));
    return pixels.back();
}

std::span<float> Frame::addChannelForOverwrite(std::string name) {
    checkNewName(name);
    names.reserve(names.size() + 1);
    pixels.emplace_back(pixelCount());  // default-initialized: see PlaneAllocator::construct
    names.push_back(std::move(name));
    return pixels.back();
}

bool Frame::hasChannel(std::string_view name) const {
    return std::find(names.begin(), names.end(), name) != names.end();
}

std::size_t Frame::indexOf(std::string_view name) const {
    auto found = std::find(names.begin(), names.end(), name);
    if (found == names.end()) {
        throw std::out_of_range("no channel '" + std::string(name) + "' in frame (channels: " +
                                (names.empty() ? std::string("none") : joined(names)) + ")");
    }
    return static_cast<std::size_t>(found - names.begin());
}

std::span<float> Frame::channel(std::string_view name) { return pixels[indexOf(name)]; }

std::span<const float> Frame::channel(std::string_view name) const {
    return pixels[indexOf(name)];
}

float Frame::at(std::string_view channelName, int x, int y) const {
    const auto& values = pixels[indexOf(channelName)];
    if (x < 0 || x >= w || y < 0 || y >= h) {
        throw std::out_of_range("pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                ") is outside the " + std::to_string(w) + "x" +
                                std::to_string(h) + " frame");
    }
    return values[static_cast<std::size_t>(y) * w + x];
}

std::vector<std::string> Frame::layers() const {
    std::set<std::string, std::less<>> distinct;
    for (const std::string& name : names) {
        std::string_view layer = layerOf(name);
        if (!layer.empty()) distinct.emplace(layer);
    }
    return {distinct.begin(), distinct.end()};
}

std::vector<std::string> Frame::layerChannels(std::string_view layer) const {
    std::vector<std::string> members;
    for (const std::string& name : names) {
        if (layerOf(name) == layer) members.push_back(name);
    }
    return members;
}

std::string_view layerOf(std::string_view channelName) {
    std::size_t dot = channelName.rfind('.');
    return dot == std::string_view::npos ? std::string_view{} : channelName.substr(0, dot);
}

std::ostream& operator<<(std::ostream& out, const Frame& frame) {
    return out << "Frame " << frame.width() << "x" << frame.height() << " ["
               << joined(frame.channelNames()) << "]";
}

}  // namespace shadecheck::image
