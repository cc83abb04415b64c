// A scene's meshes in GL buffers: one vertex array for every object, drawn per object.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "raster/gl_object.h"
#include "scenes/scene.h"

namespace shadecheck::raster {

// Vertex attribute locations: keep in sync with raster/shaders/surface.vert.
inline constexpr unsigned int positionAttribute = 0;
inline constexpr unsigned int normalAttribute = 1;

// One object's triangles within the shared buffers.
struct DrawRange {
    std::size_t firstIndex = 0;  // into the index buffer
    std::size_t indexCount = 0;  // 3 per triangle
    int baseVertex = 0;          // added to every index of the object
};

// All objects' vertices (object space, position and normal interleaved) in one vertex
// buffer and all their triangles in one index buffer, so a frame binds one vertex
// array and issues one draw call per object (glDrawElementsBaseVertex). One draw per
// object makes gl_PrimitiveID count from 0 within each object: the primID layer is
// the triangle's index in Object::mesh.
class SceneBuffers {
public:
    SceneBuffers();

    // Copies every object's mesh into the buffers, reusing their storage (and the
    // staging memory) when the new scene fits. rotateTriangleNormals is a planted bug
    // for mutation testing (raster/mutation.h): each triangle gets vertices of its own,
    // corner k with the position of corner k and the normal of corner k + 1 (mod 3).
    void upload(const scenes::Scene& scene, bool rotateTriangleNormals = false);

    // What upload holds for the scene, in staging and again in the GL buffers: an upper
    // bound, counting rotateTriangleNormals' three vertices per triangle.
    static std::size_t bytesFor(const scenes::Scene& scene);

    void bind() const;
    const std::vector<DrawRange>& ranges() const { return drawRanges; }

private:
    struct Vertex {
        glm::vec3 position;
        glm::vec3 normal;
    };
    static_assert(sizeof(Vertex) == 24);

    GlObject vertexArray;
    GlObject vertexBuffer;
    GlObject indexBuffer;
    std::size_t vertexCapacity = 0;  // bytes allocated in each GL buffer
    std::size_t indexCapacity = 0;
    std::vector<Vertex> vertices;    // staging, reused
    std::vector<std::uint32_t> indices;
    std::vector<DrawRange> drawRanges;
};

}  // namespace shadecheck::raster
