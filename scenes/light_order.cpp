#include "scenes/light_order.h"

namespace shadecheck::scenes {

std::vector<std::size_t> lightSumOrder(const std::vector<Light>& lights) {
    std::vector<std::size_t> order;
    order.reserve(lights.size());
    for (LightType kind : lightSumKinds) {
        for (std::size_t i = 0; i < lights.size(); ++i) {
            if (lights[i].type == kind) order.push_back(i);
        }
    }
    return order;
}

}  // namespace shadecheck::scenes
