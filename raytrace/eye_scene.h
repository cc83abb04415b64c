// The scene's objects moved to eye space, and the Embree BVH over them.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "image/plane_allocator.h"
#include "raytrace/ellipsoid.h"
#include "raytrace/embree_device.h"
#include "raytrace/teapot_surface.h"
#include "scenes/scene.h"

namespace shadecheck::raytrace {

// One object as the tracer shades it. Everything is in eye space (the eye at the
// origin looking down -z), where both engines shade, so a hit needs no transform.
struct EyeObject {
    int id = 0;  // scenes::Object::id, written to the objectID layer
    scenes::Material material;
    // Vertices by view * model in float, as a vertex shader computes them; normals by
    // the inverse transpose of its 3x3 part, as they come out of it (what GL's vertex
    // shader hands Phong to interpolate: under a non-uniform scale their lengths differ,
    // which weights the interpolation) and renormalized (what the formula needs at a
    // vertex, for Gouraud and flat).
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::uvec3> triangles;
    // The transformed (not renormalized) normals at each triangle's three corners, kept
    // per triangle: a Phong hit reads one 36-byte record, which can be fetched as soon
    // as the hit's primID is known, instead of the triangle's indices and then three
    // vertices elsewhere (two dependent cache misses on a large mesh). 36 MB for 1M
    // triangles, on huge pages as Frame's planes are: a frame's hits read records all
    // over it, and on 4 KiB pages most of those fetches first missed the TLB (perf: the
    // prefetch instruction was 2% of the 1M-triangle frame).
    using CornerNormals = std::array<glm::vec3, 3>;
    std::vector<CornerNormals, image::PlaneAllocator<CornerNormals>> cornerNormals;
    // Set when the analytic surface replaces the tessellation (`exact` mode).
    std::optional<Ellipsoid> ellipsoid;
    // Set for a teapot in `exact` mode: the mesh above is then the fine one
    // (exactTeapotLevel), inflated by TeapotSurface::meshGap, whose hits are refined onto
    // the patches (teapot_geometry.h, surface.h); it has no cornerNormals.
    std::optional<TeapotSurface> teapot;
};

// How many hits on teapots (`exact`) were refined onto the Bezier surface, and how many
// kept their tessellated hit because Newton found no root there (teapot_surface.h).
struct RefinementCounts {
    std::uint64_t refined = 0;
    std::uint64_t fallback = 0;
};

// The BVH (RTC_SCENE_FLAG_ROBUST: no rays slip through shared edges) over one
// geometry per object, geomID = index of the object in scene.objects: triangle meshes,
// or, when trueSurfaces is set (`exact`), ellipsoid user geometry for analytic spheres
// and a teapot's fine tessellation with its TeapotSurface.
class EyeScene {
public:
    // Builds and commits the BVH; throws std::runtime_error on an Embree error.
    EyeScene(const EmbreeDevice& device, const scenes::Scene& scene, bool trueSurfaces);
    ~EyeScene();
    EyeScene(const EyeScene&) = delete;
    EyeScene& operator=(const EyeScene&) = delete;

    RTCScene handle() const { return bvh; }
    const EyeObject& object(unsigned geomID) const { return objects[geomID]; }
    std::size_t objectCount() const { return objects.size(); }

    // How far secondary rays start off the surface, along the geometric normal.
    // A fixed epsilon is wrong for both a tiny and a huge scene: the rounding error of
    // a hit point grows with its coordinates, so the offset is 1e-4 times the largest
    // eye-space coordinate of the geometry Embree can hit (PLATFORM_FACTS.md: 1e-4 on a
    // unit-sized scene gave no acne where a tnear epsilon did). That is ~1000x float's
    // relative precision and far below any feature of the course scenes. (A teapot's
    // inflated mesh, which sticks out beyond this offset, has hits only on its surface:
    // the one a ray leaves from lies behind it, teapot_geometry.h.)
    float rayOffset() const { return offset; }

    // Counted by the tracer's threads as they refine (surface.cpp); reset per frame.
    void countRefinements(const RefinementCounts& counts) const;
    RefinementCounts refinements() const;
    void resetRefinements() const;

private:
    std::vector<EyeObject> objects;
    mutable std::atomic<std::uint64_t> refined{0}, fallback{0};
    RTCScene bvh = nullptr;
    float offset = 1e-4f;
};

}  // namespace shadecheck::raytrace
