#include "raytrace/eye_scene.h"

#include <algorithm>
#include <cstring>
#include <initializer_list>
#include <utility>

#include "raytrace/ray_check.h"
#include "raytrace/teapot_geometry.h"
#include "scenes/camera.h"
#include "scenes/teapot.h"

namespace shadecheck::raytrace {

namespace {

// Moves a mesh's vertices to eye space in place, by the same matrices the rasterizer
// uses (scenes/camera.h), so that both engines shade the same eye-space floats: the
// normals as the vertex shader's normal matrix gives them, not yet unit length.
void transformVertices(const scenes::Object& object, const glm::mat4& view, std::vector<glm::vec3>& positions,
                       std::vector<glm::vec3>& normals) {
    const glm::mat4 modelView = scenes::modelViewMatrix(view, object.model);
    const glm::mat3 normalMatrix = scenes::normalMatrix(modelView);
    for (glm::vec3& p : positions) p = glm::vec3(modelView * glm::vec4(p, 1.0f));
    for (glm::vec3& n : normals) n = normalMatrix * n;
}

EyeObject toEyeSpace(const scenes::Object& object, const scenes::Mesh& mesh, const glm::mat4& view) {
    EyeObject eye;
    eye.id = object.id;
    eye.material = object.material;
    eye.positions = mesh.positions;
    std::vector<glm::vec3> transformed = mesh.normals;
    transformVertices(object, view, eye.positions, transformed);
    eye.normals.reserve(transformed.size());
    for (glm::vec3 n : transformed) eye.normals.push_back(glm::normalize(n));
    eye.triangles = mesh.triangles;
    eye.cornerNormals.reserve(eye.triangles.size());
    for (const glm::uvec3& t : eye.triangles) {
        eye.cornerNormals.push_back({transformed[t[0]], transformed[t[1]], transformed[t[2]]});
    }
    return eye;
}

// A teapot in `exact` mode: its fine mesh (exactTeapotLevel), inflated by its gap to the
// surface so that it encloses it: every ray that meets the surface meets the mesh first,
// nearby (teapot_geometry.h). The tessellation's vectors are moved in and transformed in
// place, and there are no corner normals, as its hits take the patches' normal
// (surface.cpp): that spares 7.2 MB of fresh memory at level 32 (1.6 MB of triangles,
// 4.7 MB of corner normals, three vertex arrays), which costs 2-3 ms a MB on these VMs.
EyeObject fineTeapotToEyeSpace(const scenes::Object& object, float size, const glm::mat4& view) {
    scenes::Mesh fine = scenes::tessellateTeapot(size, exactTeapotLevel);
    EyeObject eye;
    eye.id = object.id;
    eye.material = object.material;
    eye.positions = std::move(fine.positions);
    eye.normals = std::move(fine.normals);
    eye.triangles = std::move(fine.triangles);
    transformVertices(object, view, eye.positions, eye.normals);
    for (glm::vec3& n : eye.normals) n = glm::normalize(n);
    eye.teapot = makeTeapotSurface(glm::dmat4(view) * glm::dmat4(object.model), size);
    const auto inflation = static_cast<float>(eye.teapot->meshGap);
    for (std::size_t i = 0; i < eye.positions.size(); ++i) eye.positions[i] += inflation * eye.normals[i];
    return eye;
}

RTCGeometry newTriangleGeometry(RTCDevice device, const EyeObject& object) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // The vertices in an Embree-owned buffer: it comes padded so the last vertex can be
    // read with a 16-byte load, which our tightly packed vector is not. The index buffer
    // needs no padding and is shared: `object` outlives the geometry (EyeScene), and a
    // copy would be fresh memory, 1.6 MB for the exact teapot's fine mesh.
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(glm::vec3), object.positions.size()));
    if (vertices) std::memcpy(vertices, object.positions.data(), object.positions.size() * sizeof(glm::vec3));
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, object.triangles.data(), 0,
                               sizeof(glm::uvec3), object.triangles.size());
    return geometry;
}

}  // namespace

EyeScene::EyeScene(const EmbreeDevice& device, const scenes::Scene& scene, bool trueSurfaces) {
    const glm::mat4& view = scene.camera.view;
    objects.reserve(scene.objects.size());
    // The extent of what Embree can hit: it leaves out triangles with a vertex beyond
    // its range (ray_check.h), so such a vertex is not counted, or one at 1e30 would
    // start every secondary ray 1e26 off its surface (and outside Embree's range).
    float extent = 0.0f;
    auto include = [&extent](std::initializer_list<float> coordinates) {
        float largest = 0.0f;
        for (float c : coordinates) largest = std::max(largest, std::abs(c));
        if (largest <= largestRayCoordinate) extent = std::max(extent, largest);
    };
    for (const scenes::Object& object : scene.objects) {
        if (trueSurfaces && object.sphere) {
            EyeObject eye;
            eye.id = object.id;
            eye.material = object.material;
            eye.ellipsoid = makeEllipsoid(glm::dmat4(view) * glm::dmat4(object.model), *object.sphere);
            const RTCBounds& b = eye.ellipsoid->eyeBounds;
            include({b.lower_x, b.lower_y, b.lower_z, b.upper_x, b.upper_y, b.upper_z});
            objects.push_back(std::move(eye));
        } else if (trueSurfaces && object.teapotSize) {
            EyeObject eye = fineTeapotToEyeSpace(object, *object.teapotSize, view);
            for (glm::vec3 p : eye.positions) include({p.x, p.y, p.z});
            objects.push_back(std::move(eye));
        } else {
            objects.push_back(toEyeSpace(object, object.mesh, view));
            for (glm::vec3 p : objects.back().positions) include({p.x, p.y, p.z});
        }
    }
    if (extent > 0.0f) offset = 1e-4f * extent;

    bvh = rtcNewScene(device.handle());
    rtcSetSceneFlags(bvh, RTC_SCENE_FLAG_ROBUST);
    for (unsigned geomID = 0; geomID < objects.size(); ++geomID) {
        const EyeObject& object = objects[geomID];
        RTCGeometry geometry = nullptr;
        if (object.ellipsoid) {
            geometry = newEllipsoidGeometry(device.handle(), &*object.ellipsoid);
        } else if (!object.triangles.empty()) {
            geometry = newTriangleGeometry(device.handle(), object);
            if (object.teapot) setTeapotFilters(geometry, &*object.teapot);
        } else {
            continue;  // an object without triangles (an empty OBJ) is never hit
        }
        rtcCommitGeometry(geometry);
        rtcAttachGeometryByID(bvh, geometry, geomID);
        rtcReleaseGeometry(geometry);  // the scene holds its own reference
    }
    rtcCommitScene(bvh);
    try {
        device.throwIfFailed("the BVH build");
    } catch (...) {
        rtcReleaseScene(bvh);  // the destructor does not run for a throwing constructor
        throw;
    }
}

EyeScene::~EyeScene() {
    rtcReleaseScene(bvh);
}

void EyeScene::countRefinements(const RefinementCounts& counts) const {
    if (counts.refined) refined.fetch_add(counts.refined, std::memory_order_relaxed);
    if (counts.fallback) fallback.fetch_add(counts.fallback, std::memory_order_relaxed);
}

RefinementCounts EyeScene::refinements() const {
    return {refined.load(std::memory_order_relaxed), fallback.load(std::memory_order_relaxed)};
}

void EyeScene::resetRefinements() const {
    refined.store(0, std::memory_order_relaxed);
    fallback.store(0, std::memory_order_relaxed);
}

}  // namespace shadecheck::raytrace
