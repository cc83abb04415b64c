#include "raster/scene_buffers.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "raster/gl.h"
#include "raster/gl_check.h"

namespace shadecheck::raster {
namespace {

// glBufferData when the data outgrow the buffer, else glBufferSubData into it.
void fill(GLenum target, std::size_t bytes, const void* data, std::size_t& capacity) {
    if (bytes > capacity) {
        glBufferData(target, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
        capacity = bytes;
    } else if (bytes > 0) {
        glBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data);
    }
}

}  // namespace

SceneBuffers::SceneBuffers()
    : vertexArray(GlObject::create(GlKind::vertexArray)),
      vertexBuffer(GlObject::create(GlKind::buffer)),
      indexBuffer(GlObject::create(GlKind::buffer)) {
    glBindVertexArray(vertexArray.get());
    glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer.get());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer.get());  // recorded in the vertex array
    glEnableVertexAttribArray(positionAttribute);
    glVertexAttribPointer(positionAttribute, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(normalAttribute);
    glVertexAttribPointer(normalAttribute, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, normal)));
    glBindVertexArray(0);
    checkGl("setting up the vertex array");
}

void SceneBuffers::upload(const scenes::Scene& scene, bool rotateTriangleNormals) {
    vertices.clear();
    indices.clear();
    drawRanges.clear();
    for (const scenes::Object& object : scene.objects) {
        const scenes::Mesh& mesh = object.mesh;
        if (mesh.normals.size() != mesh.positions.size()) {
            throw std::invalid_argument("object " + std::to_string(object.id) + " has " +
                                        std::to_string(mesh.positions.size()) + " positions but " +
                                        std::to_string(mesh.normals.size()) + " normals");
        }
        if (vertices.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
            throw std::invalid_argument("the scene has too many vertices for one vertex buffer");
        }
        DrawRange range;
        range.firstIndex = indices.size();
        range.indexCount = mesh.triangles.size() * 3;
        range.baseVertex = static_cast<int>(vertices.size());
        if (!rotateTriangleNormals) {
            for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
                vertices.push_back({mesh.positions[i], mesh.normals[i]});
            }
        }
        for (const glm::uvec3& triangle : mesh.triangles) {
            for (int k = 0; k < 3; ++k) {
                if (triangle[k] >= mesh.positions.size()) {
                    throw std::invalid_argument("object " + std::to_string(object.id) +
                                                " has a triangle with vertex index " +
                                                std::to_string(triangle[k]) + " out of range");
                }
            }
            for (int k = 0; k < 3; ++k) {
                if (rotateTriangleNormals) {
                    indices.push_back(static_cast<std::uint32_t>(vertices.size() - static_cast<std::size_t>(range.baseVertex)));
                    vertices.push_back({mesh.positions[triangle[k]], mesh.normals[triangle[(k + 1) % 3]]});
                } else {
                    indices.push_back(triangle[k]);
                }
            }
        }
        drawRanges.push_back(range);
    }
    glBindVertexArray(vertexArray.get());
    glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer.get());
    fill(GL_ARRAY_BUFFER, vertices.size() * sizeof(Vertex), vertices.data(), vertexCapacity);
    fill(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(std::uint32_t), indices.data(), indexCapacity);
    glBindVertexArray(0);
    checkGl("uploading the scene's meshes");
}

std::size_t SceneBuffers::bytesFor(const scenes::Scene& scene) {
    std::size_t bytes = 0;
    for (const scenes::Object& object : scene.objects) {
        const std::size_t triangles = object.mesh.triangles.size();
        const std::size_t vertices = std::max(object.mesh.positions.size(), 3 * triangles);
        bytes += vertices * sizeof(Vertex) + 3 * triangles * sizeof(std::uint32_t);
    }
    return 2 * bytes;
}

void SceneBuffers::bind() const {
    glBindVertexArray(vertexArray.get());
}

}  // namespace shadecheck::raster
