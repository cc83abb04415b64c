#include "raytrace/embree_device.h"

#include <stdexcept>

namespace shadecheck::raytrace {

std::string_view toString(RTCError code) {
    switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
    }
    return "unrecognized error code";
}

EmbreeDevice::EmbreeDevice() {
    device = rtcNewDevice(nullptr);
    if (!device) {
        throw std::runtime_error("Embree: cannot create a device: " +
                                 std::string(toString(rtcGetDeviceError(nullptr))));
    }
    rtcSetDeviceErrorFunction(device, &EmbreeDevice::onError, this);
}

EmbreeDevice::~EmbreeDevice() {
    rtcReleaseDevice(device);
}

void EmbreeDevice::onError(void* self, RTCError code, const char* message) {
    auto* owner = static_cast<EmbreeDevice*>(self);
    std::lock_guard lock(owner->mutex);
    if (owner->firstError.empty()) {
        owner->firstError = std::string(toString(code)) + ": " + (message ? message : "(no message)");
    }
}

void EmbreeDevice::throwIfFailed(std::string_view stage) const {
    std::lock_guard lock(mutex);
    if (!firstError.empty()) {
        throw std::runtime_error("Embree error during " + std::string(stage) + ": " + firstError);
    }
}

}  // namespace shadecheck::raytrace
