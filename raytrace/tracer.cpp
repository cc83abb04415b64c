#include "raytrace/tracer.h"

#include <chrono>
#include <string>
#include <vector>

#include <tbb/info.h>

#include "image/aov.h"
#include "raytrace/camera_rays.h"
#include "raytrace/embree_device.h"
#include "raytrace/eye_scene.h"
#include "raytrace/fp_mode.h"
#include "raytrace/frame_loop.h"
#include "raytrace/lights.h"
#include "raytrace/teapot_surface.h"
#include "raytrace/vertex_shades.h"
#include "scenes/teapot.h"

namespace shadecheck::raytrace {

std::string_view toString(TraceShading shading) {
    switch (shading) {
    case TraceShading::flat: return "flat";
    case TraceShading::gouraud: return "gouraud";
    case TraceShading::phong: return "phong";
    case TraceShading::exact: return "exact";
    }
    return "?";
}

std::optional<TraceShading> parseTraceShading(std::string_view word) {
    for (TraceShading s : {TraceShading::flat, TraceShading::gouraud, TraceShading::phong, TraceShading::exact}) {
        if (word == toString(s)) return s;
    }
    return std::nullopt;
}

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

struct Tracer::Impl {
    Impl(const scenes::Scene& scene, const TraceOptions& options)
        : options(options),
          simulated(scene.effects.restrictedTo(options.allowedEffects)),
          sceneName(scene.sourceName),
          camera(scene.camera, scene.width, scene.height),
          lights(prepareLights(scene.lights, simulated)),
          arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic),
          bvh(buildScene(scene)),
          // maxdepth counts ray segments, the primary one included: maxdepth 1 is no
          // reflection (SCENE_LANGUAGE.md, "Effects"), the default 5 is four bounces.
          settings{options.shading, simulated.shadows, simulated.reflection,
                   simulated.reflection ? scene.maxDepth : 1},
          vertexShades(sharesVertexShades(options.shading)
                           ? std::make_unique<VertexShades>(*bvh, lights, simulated.shadows)
                           : nullptr) {}

    static bool sharesVertexShades(TraceShading mode) {
        return mode == TraceShading::gouraud || mode == TraceShading::flat;
    }

    // The build runs in Embree's own task arena on all cores, whatever options.threads
    // says: the only build-thread setting Embree has is process-wide (EmbreeDevice),
    // and committing inside a smaller arena of ours measurably left Embree one thread.
    // The BVH is the same for any thread count (tests/test_tracer.cpp checks the frame).
    std::unique_ptr<EyeScene> buildScene(const scenes::Scene& scene) {
        auto start = std::chrono::steady_clock::now();
        ScopedFlushDenormals flush;
        auto built = std::make_unique<EyeScene>(device, scene, options.shading == TraceShading::exact);
        buildMs = millisecondsSince(start);
        return built;
    }

    TraceOptions options;
    scenes::Effects simulated;
    std::string sceneName;
    EmbreeDevice device;
    CameraRays camera;
    std::vector<TraceLight> lights;
    tbb::task_arena arena;  // the trace's threads, kept across frames (see frame_loop.h)
    double buildMs = 0.0;  // declared before bvh: buildScene() sets it while bvh is initialized
    std::unique_ptr<EyeScene> bvh;  // destroyed before device, which it needs
    TraceSettings settings;
    // Kept across frames, so that a frame reuses its memory (fresh pages are slow here).
    std::unique_ptr<VertexShades> vertexShades;
};

Tracer::Tracer(const scenes::Scene& scene, const TraceOptions& options)
    : impl(std::make_unique<Impl>(scene, options)) {}

Tracer::~Tracer() = default;

const scenes::Effects& Tracer::simulated() const { return impl->simulated; }

double Tracer::buildMs() const { return impl->buildMs; }

image::Frame Tracer::render(TraceStats* stats) const {
    image::Frame frame = image::aov::makeRenderFrame(impl->camera.width(), impl->camera.height());
    render(frame, stats);
    return frame;
}

void Tracer::render(image::Frame& frame, TraceStats* stats) const {
    auto start = std::chrono::steady_clock::now();
    impl->bvh->resetRefinements();
    RayCounts counts = renderFrame(*impl->bvh, impl->camera, impl->lights, impl->settings, impl->arena, frame,
                                   impl->vertexShades.get());
    impl->device.throwIfFailed("tracing");
    double traceMs = millisecondsSince(start);

    auto& meta = frame.metadata();
    meta[std::string(image::aov::engineKey)] = "trace";
    meta[std::string(image::aov::shadingKey)] = std::string(toString(impl->options.shading));
    meta[std::string(image::aov::effectsKey)] = scenes::toString(impl->simulated);
    meta[std::string(image::aov::sceneKey)] = impl->sceneName;
    meta[std::string(raysKey)] = "primary=" + std::to_string(counts.primary) + " shadow=" +
                                 std::to_string(counts.shadow) + " reflection=" + std::to_string(counts.reflection);
    const RefinementCounts refinements = impl->bvh->refinements();
    if (refinements.refined + refinements.fallback > 0) {
        meta[std::string(refinementKey)] = "refined=" + std::to_string(refinements.refined) +
                                           " fallback=" + std::to_string(refinements.fallback);
    }
    if (stats) {
        stats->simulated = impl->simulated;
        stats->primaryRays = counts.primary;
        stats->shadowRays = counts.shadow;
        stats->reflectionRays = counts.reflection;
        stats->refinedHits = refinements.refined;
        stats->refinementFallbacks = refinements.fallback;
        stats->buildMs = impl->buildMs;
        stats->traceMs = traceMs;
    }
}

image::Provenance provenance(const TraceOptions& options) {
    static const image::Provenance device = [] {
        const EmbreeDevice embree;
        const auto property = [&](RTCDeviceProperty p) { return rtcGetDeviceProperty(embree.handle(), p); };
        image::Provenance r;
        r.set("embree.version", std::to_string(property(RTC_DEVICE_PROPERTY_VERSION_MAJOR)) + "." +
                                    std::to_string(property(RTC_DEVICE_PROPERTY_VERSION_MINOR)) + "." +
                                    std::to_string(property(RTC_DEVICE_PROPERTY_VERSION_PATCH)));
        const bool native4 = property(RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED) != 0;
        const bool native8 = property(RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) != 0;
        const bool native16 = property(RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) != 0;
        std::string packets = std::string(native4 ? "4 " : "") + (native8 ? "8 " : "") + (native16 ? "16 " : "");
        r.set("embree.native_packets", packets.empty() ? "none" : packets.substr(0, packets.size() - 1));
        r.set("embree.isa", native16  ? "avx512 (inferred from 16-wide packets)"
                            : native8 ? "avx or avx2 (inferred from 8-wide packets)"
                            : native4 ? "sse (inferred from 4-wide packets)"
                                      : "unknown");
        const ssize_t tasking = property(RTC_DEVICE_PROPERTY_TASKING_SYSTEM);
        r.set("embree.tasking", tasking == 0 ? "internal" : tasking == 1 ? "TBB" : tasking == 2 ? "PPL" : "unknown");
        return r;
    }();
    image::Provenance record = device;
    record.set("trace.threads", std::to_string(options.threads > 0 ? options.threads : tbb::info::default_concurrency()));
    return record;
}

std::size_t tracerBytes(const scenes::Scene& scene) {
    std::size_t bytes = 0;
    std::size_t allVertices = 0;
    for (const scenes::Object& object : scene.objects) {
        allVertices += object.mesh.positions.size();
        const std::size_t vertices = object.mesh.positions.size();
        const std::size_t triangles = object.mesh.triangles.size();
        // EyeObject: positions, normals, triangles, corner normals; Embree: vertices (the
        // indices it shares, eye_scene.cpp).
        bytes += vertices * 2 * sizeof(glm::vec3) + triangles * (sizeof(glm::uvec3) + sizeof(EyeObject::CornerNormals));
        bytes += (vertices + 1) * sizeof(glm::vec3);
        bytes += triangles * bvhBytesPerTriangle;
        // `exact` traces a teapot's fine tessellation instead (teapot_surface.h): counted
        // too, as a verify run traces both. It keeps no corner normals (eye_scene.cpp).
        if (object.teapotSize) {
            const std::size_t fine = scenes::teapotTriangleCount(exactTeapotLevel);
            const std::size_t fineVertices = 32 * (exactTeapotLevel + 1) * (exactTeapotLevel + 1);
            bytes += fineVertices * 3 * sizeof(glm::vec3) + fine * sizeof(glm::uvec3);
            bytes += fine * bvhBytesPerTriangle;
        }
    }
    // Gouraud and flat keep each vertex's light for the frame.
    bytes += VertexShades::bytes(allVertices, scene.lights.size(), scene.effects.shadows);
    return bytes;
}

image::Frame trace(const scenes::Scene& scene, const TraceOptions& options, TraceStats* stats) {
    Tracer tracer(scene, options);
    return tracer.render(stats);
}

TraceShading traceShadingFor(scenes::ShadingMode mode) {
    switch (mode) {
    case scenes::ShadingMode::flat: return TraceShading::flat;
    case scenes::ShadingMode::gouraud: return TraceShading::gouraud;
    case scenes::ShadingMode::phong: return TraceShading::phong;
    }
    return TraceShading::phong;
}

}  // namespace shadecheck::raytrace
