// OBJ loading: tinyobjloader parses; indices are checked, faces triangulated and shaded here.
#include "scenes/obj_loader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <span>
#include <tuple>
#include <utility>
#include <vector>

#include <tiny_obj_loader.h>

namespace shadecheck::scenes {

ObjError::ObjError(std::filesystem::path path, const std::string& problem)
    : std::runtime_error(path.string() + ": " + problem), filePath(std::move(path)) {}

namespace {

// tinyobjloader ends each message with a newline and may append several.
std::string oneLine(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::replace(text.begin(), text.end(), '\r', ' ');
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

std::optional<glm::dvec3> unit(glm::dvec3 v) {
    const double length = glm::length(v);
    if (!(std::isfinite(length) && length > 0.0)) return std::nullopt;
    return v / length;
}

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// Closed test (a point on an edge counts as inside), for a counter-clockwise triangle.
bool insideTriangle(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return cross2(b - a, p - a) >= 0.0 && cross2(c - b, p - b) >= 0.0 && cross2(a - c, p - c) >= 0.0;
}

using Triangle = std::array<std::size_t, 3>;

// Ear clipping of a simple polygon given counter-clockwise in 2D: cut off a corner that
// turns left and whose triangle holds no other corner, until three corners are left.
// Scanning from corner 0, a convex polygon comes out as the fan (0 1 2) (0 2 3) ...
std::vector<Triangle> clipEars(const std::vector<glm::dvec2>& q) {
    std::vector<std::size_t> left(q.size());
    std::iota(left.begin(), left.end(), std::size_t{0});
    std::vector<Triangle> triangles;
    while (left.size() > 3) {
        const std::size_t m = left.size();
        std::size_t ear = m;
        for (std::size_t k = 0; k < m && ear == m; ++k) {
            const glm::dvec2 a = q[left[k]], b = q[left[(k + 1) % m]], c = q[left[(k + 2) % m]];
            if (cross2(b - a, c - b) <= 0.0) continue;  // b is a reflex or straight corner
            bool empty = true;
            for (std::size_t other = 3; other < m && empty; ++other)
                empty = !insideTriangle(q[left[(k + other) % m]], a, b, c);
            if (empty) ear = k;
        }
        // A polygon that crosses itself may have no ear: cut at corner 0 anyway, so that
        // every polygon of m corners still gives m - 2 triangles.
        if (ear == m) ear = 0;
        triangles.push_back({left[ear], left[(ear + 1) % m], left[(ear + 2) % m]});
        left.erase(left.begin() + static_cast<std::ptrdiff_t>((ear + 1) % m));
    }
    triangles.push_back({left[0], left[1], left[2]});
    return triangles;
}

// Newell's method: N = 1/2 sum_i (p_i - p_0) x (p_(i+1) - p_0) is the area vector of a
// planar polygon, pointing to the side from which its corners run counter-clockwise, and
// an averaged plane normal for a slightly non-planar one.
glm::dvec3 areaVector(const std::vector<glm::dvec3>& p) {
    glm::dvec3 sum(0.0);
    for (std::size_t i = 1; i + 1 < p.size(); ++i) sum += glm::cross(p[i] - p[0], p[i + 1] - p[0]);
    return 0.5 * sum;
}

// Triangles of a polygon as corner indices, counter-clockwise about `normal`: ear
// clipping in the polygon's plane, seen along the normal through an orthonormal basis
// (t1, t2) with t1 x t2 = n, so the 2D polygon is counter-clockwise too.
std::vector<Triangle> triangulate(const std::vector<glm::dvec3>& p, std::optional<glm::dvec3> normal) {
    if (p.size() == 3) return {{0, 1, 2}};
    if (!normal) {  // zero area: no plane to work in, any split will do
        std::vector<Triangle> fan;
        for (std::size_t k = 1; k + 1 < p.size(); ++k) fan.push_back({0, k, k + 1});
        return fan;
    }
    const glm::dvec3 n = *normal;
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 t1 = glm::normalize(glm::cross(n, helper));
    const glm::dvec3 t2 = glm::cross(n, t1);
    std::vector<glm::dvec2> q;
    q.reserve(p.size());
    for (const glm::dvec3& point : p) q.emplace_back(glm::dot(point - p[0], t1), glm::dot(point - p[0], t2));
    return clipEars(q);
}

// Collects triangles into a Mesh, one vertex per distinct (position, normal) pair.
class MeshAssembler {
public:
    MeshAssembler(const std::filesystem::path& path, const tinyobj::attrib_t& attrib)
        : path(path), attrib(attrib), positionCount(attrib.vertices.size() / 3),
          normalCount(attrib.normals.size() / 3) {}

    void addFace(std::size_t number, std::span<const tinyobj::index_t> corners) {
        std::vector<glm::dvec3> points;
        std::vector<std::uint32_t> positionIds;
        std::vector<std::optional<glm::dvec3>> normals;
        for (const tinyobj::index_t& corner : corners) {
            positionIds.push_back(checkedPosition(number, corner.vertex_index));
            points.push_back(position(positionIds.back()));
            normals.push_back(fileNormal(number, corner.normal_index));
        }
        const std::optional<glm::dvec3> polygonNormal = unit(areaVector(points));
        for (const Triangle& t : triangulate(points, polygonNormal)) {
            const std::optional<glm::dvec3> flat =
                polygonNormal ? polygonNormal
                              : unit(glm::cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]));
            std::array<std::uint32_t, 3> ids{};
            bool shaded = true;
            for (int k = 0; k < 3 && shaded; ++k) {
                const std::optional<glm::dvec3> normal = normals[t[k]] ? normals[t[k]] : flat;
                shaded = normal.has_value();
                if (shaded) ids[k] = vertex(positionIds[t[k]], glm::vec3(*normal));
            }
            // No normal from the file and zero area: nothing to shade it with, and it
            // covers no pixel anyway.
            if (shaded) mesh.triangles.emplace_back(ids[0], ids[1], ids[2]);
        }
    }

    Mesh take() { return std::move(mesh); }

private:
    // tinyobjloader has made the indices 0-based; a negative result is a relative index
    // that reaches back past the first definition.
    [[noreturn]] void badIndex(std::size_t face, int index, const char* what, const char* whats,
                               std::size_t count) const {
        const std::string where = "face " + std::to_string(face) + " has ";
        if (index < 0)
            throw ObjError(path, where + "a relative " + what + " index that reaches before the first one");
        throw ObjError(path, where + what + " index " + std::to_string(index + 1) + ", but the file defines " +
                                 std::to_string(count) + " " + (count == 1 ? what : whats));
    }

    std::uint32_t checkedPosition(std::size_t face, int index) const {
        if (index < 0 || static_cast<std::size_t>(index) >= positionCount)
            badIndex(face, index, "vertex", "vertices", positionCount);
        const glm::dvec3 p = position(static_cast<std::uint32_t>(index));
        if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
            throw ObjError(path, "vertex " + std::to_string(index + 1) + " is not finite");
        return static_cast<std::uint32_t>(index);
    }

    // The file's normal, normalized; none where the corner has none (tinyobjloader's -1;
    // so a relative index reaching exactly one before the first normal reads as none too)
    // or where it has zero length or is not finite, so that the face normal is used.
    std::optional<glm::dvec3> fileNormal(std::size_t face, int index) const {
        if (index == -1) return std::nullopt;
        if (index < 0 || static_cast<std::size_t>(index) >= normalCount)
            badIndex(face, index, "normal", "normals", normalCount);
        const auto i = static_cast<std::size_t>(index);
        return unit({attrib.normals[3 * i], attrib.normals[3 * i + 1], attrib.normals[3 * i + 2]});
    }

    glm::dvec3 position(std::uint32_t i) const {
        return {attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]};
    }

    std::uint32_t vertex(std::uint32_t positionId, glm::vec3 normal) {
        const Key key{positionId, std::bit_cast<std::uint32_t>(normal.x), std::bit_cast<std::uint32_t>(normal.y),
                      std::bit_cast<std::uint32_t>(normal.z)};
        const auto [entry, added] = ids.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
        if (added) {
            mesh.positions.emplace_back(position(positionId));
            mesh.normals.push_back(normal);
        }
        return entry->second;
    }

    using Key = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>;
    const std::filesystem::path& path;
    const tinyobj::attrib_t& attrib;
    std::size_t positionCount;
    std::size_t normalCount;
    std::map<Key, std::uint32_t> ids;
    Mesh mesh;
};

}  // namespace

Mesh loadObj(const std::filesystem::path& path) {
    std::error_code code;
    const std::filesystem::file_status status = std::filesystem::status(path, code);
    if (status.type() == std::filesystem::file_type::not_found) throw ObjError(path, "no such file");
    if (code) throw ObjError(path, "cannot be read (" + code.message() + ")");  // e.g. a locked folder
    if (std::filesystem::is_directory(status)) throw ObjError(path, "is a directory, not an OBJ file");
    std::ifstream stream(path, std::ios::binary);
    if (!stream) throw ObjError(path, std::string("cannot be read (") + std::strerror(errno) + ")");

    // No material reader: materials come from the scene, so `mtllib` lines are skipped.
    // No triangulation either: tinyobjloader's drops faces with bad indices with only a
    // warning and splits a concave quad along its shorter diagonal, which may lie
    // outside it; so faces are checked and triangulated here.
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warning, error;
    const bool parsed =
        tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &stream, nullptr, false, false);
    if (stream.bad()) throw ObjError(path, "read error");
    if (!parsed || !error.empty())
        throw ObjError(path, "tinyobjloader: " + (error.empty() ? std::string("cannot parse it") : oneLine(error)));
    // tinyobjloader skips a face of fewer than 3 corners with this warning only.
    if (warning.find("Degenerated face") != std::string::npos)
        throw ObjError(path, "a face has fewer than 3 corners");

    MeshAssembler assembler(path, attrib);
    std::size_t faceNumber = 0;  // 1-based, in file order, for messages
    for (const tinyobj::shape_t& shape : shapes) {
        const tinyobj::mesh_t& faces = shape.mesh;
        // Corner counts are unsigned chars: a larger face wraps around, and then the
        // counts no longer add up to the number of indices.
        std::size_t corners = 0;
        for (unsigned char count : faces.num_face_vertices) corners += count;
        if (corners != faces.indices.size()) throw ObjError(path, "a face has more than 255 corners");
        std::size_t offset = 0;
        for (unsigned char count : faces.num_face_vertices) {
            assembler.addFace(++faceNumber, std::span(faces.indices).subspan(offset, count));
            offset += count;
        }
    }
    Mesh mesh = assembler.take();
    if (mesh.triangles.empty()) throw ObjError(path, "no triangles (no faces, or only faces of zero area)");
    return mesh;
}

}  // namespace shadecheck::scenes
