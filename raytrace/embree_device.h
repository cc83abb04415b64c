// An Embree device with the tracer's one error callback.
#pragma once

#include <mutex>
#include <string>
#include <string_view>

#include <embree3/rtcore.h>

namespace shadecheck::raytrace {

// Owns an RTCDevice. Embree reports errors through a callback (from whichever thread
// hit them, during a build or a trace); the callback only records the first one, and
// the tracer calls throwIfFailed() after each stage, so an Embree error becomes one
// exception on the calling thread instead of a message lost in a worker.
class EmbreeDevice {
public:
    // Default configuration on purpose: "threads=N" makes Embree install a process-wide
    // tbb::global_control for as long as the device lives (measured: with a threads=1
    // device alive, every TBB parallel_for in the process ran on one thread). So the
    // BVH build uses all cores, and only the trace honours TraceOptions::threads.
    // Throws std::runtime_error if Embree cannot create a device (unsupported CPU).
    EmbreeDevice();
    ~EmbreeDevice();
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice handle() const { return device; }

    // Throws std::runtime_error("Embree error during <stage>: <code>: <message>") if
    // any error was reported since construction.
    void throwIfFailed(std::string_view stage) const;

private:
    static void onError(void* self, RTCError code, const char* message);

    RTCDevice device = nullptr;
    mutable std::mutex mutex;
    std::string firstError;  // empty while nothing failed
};

std::string_view toString(RTCError code);

}  // namespace shadecheck::raytrace
