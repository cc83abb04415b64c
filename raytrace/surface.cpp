#include "raytrace/surface.h"

namespace shadecheck::raytrace {

SurfacePoint surfacePoint(const EyeObject& object, unsigned primID, float u, float v, glm::vec3 ng,
                          glm::vec3 origin, glm::vec3 direction, float t, TraceShading mode) {
    SurfacePoint point;
    point.object = &object;
    point.primID = primID;
    point.u = u;
    point.v = v;
    point.position = origin + t * direction;
    point.viewer = origin;
    if (object.ellipsoid) {
        point.normal = glm::normalize(ng);
        point.geometricNormal = point.normal;
        return point;
    }
    const glm::uvec3 tri = object.triangles[primID];
    if (mode == TraceShading::flat) {
        point.normal = object.normals[tri[2]];
    } else {
        // As GL interpolates eyeNormal (raster/shaders/surface.vert): the transformed
        // normals, not yet unit length.
        const std::vector<glm::vec3>& n = object.transformedNormals;
        glm::vec3 sum = (1.0f - u - v) * n[tri[0]] + u * n[tri[1]] + v * n[tri[2]];
        // Vertex normals that cancel (a mesh folded onto itself) leave no direction:
        // fall back to the face's rather than shade with NaN.
        point.normal = glm::dot(sum, sum) > 0.0f ? glm::normalize(sum) : glm::normalize(ng);
    }
    // Embree's Ng for a counter-clockwise triangle points the way GL's front face does.
    // Left at Embree's length: only secondary rays need it, and they normalize it.
    point.geometricNormal = glm::dot(ng, point.normal) < 0.0f ? -ng : ng;
    return point;
}

}  // namespace shadecheck::raytrace
