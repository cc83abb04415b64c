#include "scenes/expect.h"

namespace shadecheck::scenes {

std::string Expectation::gateText() const { return metric.text + " " + op.text + " " + bound.text; }

std::string_view toString(ShadingMode mode) {
    switch (mode) {
    case ShadingMode::flat: return "flat";
    case ShadingMode::gouraud: return "gouraud";
    case ShadingMode::phong: return "phong";
    }
    return "?";
}

std::optional<ShadingMode> parseShadingMode(std::string_view word) {
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        if (word == toString(mode)) return mode;
    }
    return std::nullopt;
}

}  // namespace shadecheck::scenes
