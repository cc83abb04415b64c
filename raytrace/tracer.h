// The Embree ray tracer: the shared formulas at the true hit point, every shading mode.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "image/frame.h"
#include "image/provenance.h"
#include "scenes/scene.h"

namespace shadecheck::raytrace {

// The raster modes' exact counterparts, plus `exact`: the true surface (analytic
// spheres and ellipsoids, the teapot's Bezier patches, interpolated normals on other
// meshes), the reference for model error.
enum class TraceShading { flat, gouraud, phong, exact };

std::string_view toString(TraceShading shading);
std::optional<TraceShading> parseTraceShading(std::string_view word);
// The tracer's counterpart of a raster shading mode (flat, gouraud, phong).
TraceShading traceShadingFor(scenes::ShadingMode mode);

struct TraceOptions {
    TraceShading shading = TraceShading::phong;
    // The effects to simulate: those the scene calls for, intersected with these.
    scenes::Effects allowedEffects = scenes::Effects::all();
    // Threads that trace; 0: all cores. The BVH build always uses all cores: Embree's
    // only build-thread setting is process-wide (see embree_device.h).
    int threads = 0;
};

// What one trace did.
struct TraceStats {
    scenes::Effects simulated;  // the effects actually simulated
    // One primary ray per pixel, covered or not: width * height.
    std::uint64_t primaryRays = 0;
    // One per light per shaded point (primary and mirror hits) when shadows are
    // simulated, whatever the point's N.L; 0 otherwise.
    std::uint64_t shadowRays = 0;
    // One per mirror bounce: from each hit with a nonzero specular color, while the
    // path has fewer than maxdepth segments; 0 without reflection.
    std::uint64_t reflectionRays = 0;
    // `exact` on a teapot: hits refined onto its Bezier patches, and those that kept
    // the tessellated hit (Newton found no root: the mesh's silhouette or open edges).
    std::uint64_t refinedHits = 0;
    std::uint64_t refinementFallbacks = 0;
    double buildMs = 0.0;  // BVH build
    double traceMs = 0.0;  // rays and shading
};

// Frame metadata the tracer adds beside image/aov.h's keys: the rays cast, as
// "primary=N shadow=N reflection=N".
inline constexpr std::string_view raysKey = "shadecheck:trace.rays";
// And, in `exact` mode with a teapot, "refined=N fallback=N" (TraceStats).
inline constexpr std::string_view refinementKey = "shadecheck:trace.refinement";

// A scene prepared for tracing: eye-space geometry and its BVH, lights with the
// effects decided. Build once, render many times (benchmarks, sweeps); render() may be
// called from one thread at a time.
class Tracer {
public:
    // Throws std::runtime_error for an Embree error.
    Tracer(const scenes::Scene& scene, const TraceOptions& options);
    ~Tracer();
    Tracer(const Tracer&) = delete;
    Tracer& operator=(const Tracer&) = delete;

    const scenes::Effects& simulated() const;
    double buildMs() const;

    // A new frame with the channels of image/aov.h and the metadata filled.
    image::Frame render(TraceStats* stats = nullptr) const;
    // Into an existing frame of the scene's size with those channels (from
    // aov::makeRenderFrame): every pixel of every channel is overwritten, and the
    // metadata set. Fresh memory is slow (PLATFORM_FACTS.md), so timed loops reuse one.
    // Throws std::invalid_argument for a frame of another size, std::out_of_range for
    // a missing channel.
    void render(image::Frame& frame, TraceStats* stats = nullptr) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl;
};

// What a Tracer holds for a scene besides its frame, for the memory budget
// (verify/memory_budget.h): each mesh's eye-space copy (EyeObject), Embree's vertex
// buffer (it shares the index buffer), the BVH with its build's temporaries,
// bvhBytesPerTriangle, and the vertices' light that gouraud and flat keep for a frame
// (raytrace/vertex_shades.h).
// Embree's BVH4 over triangle4 leaves with medium quality: about 60 bytes a triangle,
// and its primitive references (32 bytes each, twice while it splits) during the build.
inline constexpr std::size_t bvhBytesPerTriangle = 128;
std::size_t tracerBytes(const scenes::Scene& scene);

// Renders the scene at scene.width x scene.height into a frame with the channels of
// image/aov.h; the frame's metadata names the effects simulated. What the layers hold:
// - R G B: I = emission + ambient + diffuse + specular (+ specular * I_R with
//   reflection); ambient = emission + ambient; diffuse and specular summed over the
//   lights that reach the point; the mirror term specular * I_R is in the specular
//   layer, so the layers add up to the color (to rounding).
// - N: the normal the mode shades with (interpolated and renormalized; flat: the
//   provoking vertex's; exact on an ellipsoid or a teapot: the analytic one); P: the hit point,
//   origin + t * direction; Z = -P.z, the depth GL clips against [zNear, zFar].
// - primID: the triangle's index in its object's mesh (0 on an exact ellipsoid; on an
//   exact teapot, in the level-32 mesh whose hit was refined, teapot_surface.h);
//   objectID: Object::id. Background: A = 0, ids -1, everything else 0.
// In gouraud and flat modes the color and layers are the vertex values (interpolated,
// or the provoking vertex's); shadows are still decided at the hit point.
// What frames traced with options come from (README, "Provenance"): embree.version;
// embree.native_packets, the packet widths Embree runs natively here; embree.isa, the
// vector ISA those imply (Embree 3 has no property that names the ISA it chose, so this
// is inferred: 16-wide needs its AVX-512 kernels, 8-wide AVX); embree.tasking; and
// trace.threads, the threads that trace.
image::Provenance provenance(const TraceOptions& options = {});

image::Frame trace(const scenes::Scene& scene, const TraceOptions& options, TraceStats* stats = nullptr);

}  // namespace shadecheck::raytrace
