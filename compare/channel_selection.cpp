// Channel matching by name, with the render-frame default of R, G, B.
#include "compare/channel_selection.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string_view>

#include "compare/not_comparable.h"
#include "image/aov.h"

namespace shadecheck::compare {

namespace {

bool contains(const std::vector<std::string>& names, std::string_view name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

// R, G, B, A lead (OpenImageIO's order for EXR files), then the reference's order.
std::vector<std::string> inReportOrder(const std::vector<std::string>& chosen,
                                       const std::vector<std::string>& referenceOrder) {
    constexpr std::array<std::string_view, 4> leading = {"R", "G", "B", "A"};
    std::vector<std::string> ordered;
    for (std::string_view name : leading) {
        if (contains(chosen, name)) ordered.emplace_back(name);
    }
    for (const std::string& name : referenceOrder) {
        if (contains(chosen, name) && !contains(ordered, name)) ordered.push_back(name);
    }
    return ordered;
}

}  // namespace

bool isRenderFrame(const image::Frame& frame) {
    for (std::string_view c : image::aov::color) {
        if (!frame.hasChannel(c)) return false;
    }
    if (frame.hasChannel(image::aov::primitiveId) || frame.hasChannel(image::aov::objectId)) {
        return true;
    }
    constexpr std::array<std::string_view, 5> aovLayers = {"ambient", "diffuse", "specular",
                                                           "N", "P"};
    for (const std::string& name : frame.channelNames()) {
        std::string_view layer = image::layerOf(name);
        if (std::find(aovLayers.begin(), aovLayers.end(), layer) != aovLayers.end()) return true;
    }
    return false;
}

ChannelSelection selectChannels(const image::Frame& reference, const image::Frame& test,
                                std::span<const std::string> requested) {
    const std::vector<std::string>& refNames = reference.channelNames();
    const std::vector<std::string>& testNames = test.channelNames();
    ChannelSelection selection;
    std::vector<std::string> common;
    for (const std::string& name : refNames) {
        if (test.hasChannel(name)) common.push_back(name);
        else selection.onlyInReference.push_back(name);
    }
    for (const std::string& name : testNames) {
        if (!reference.hasChannel(name)) selection.onlyInTest.push_back(name);
    }

    std::vector<std::string> chosen;
    if (!requested.empty()) {
        for (const std::string& name : requested) {
            if (contains(chosen, name)) {
                throw std::invalid_argument("channel " + name + " requested twice");
            }
            const char* missingFrom = !reference.hasChannel(name) ? "the reference"
                                      : !test.hasChannel(name)    ? "the test"
                                                                  : nullptr;
            if (missingFrom) {
                throw NotComparableError::channels(
                    "channel " + name + " is missing from " + missingFrom, refNames, testNames);
            }
            chosen.push_back(name);
        }
    } else if (isRenderFrame(reference) && isRenderFrame(test)) {
        chosen.assign(image::aov::color.begin(), image::aov::color.end());
    } else {
        chosen = common;
    }
    if (chosen.empty()) {
        throw NotComparableError::channels("no channel in common", refNames, testNames);
    }
    // Requested channels keep the caller's order; a default selection gets report order.
    selection.compared = requested.empty() ? inReportOrder(chosen, refNames) : chosen;
    return selection;
}

}  // namespace shadecheck::compare
