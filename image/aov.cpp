#include "image/aov.h"

#include <string>

namespace shadecheck::image::aov {

Frame makeRenderFrame(int width, int height) {
    Frame frame(width, height);
    auto add = [&frame](const auto& names) {
        for (std::string_view name : names) frame.addChannel(std::string(name));
    };
    add(color);
    frame.addChannel(std::string(coverage));
    add(ambient);
    add(diffuse);
    add(specular);
    add(normal);
    add(position);
    frame.addChannel(std::string(depth));
    frame.addChannel(std::string(primitiveId), noId);
    frame.addChannel(std::string(objectId), noId);
    return frame;
}

}  // namespace shadecheck::image::aov
