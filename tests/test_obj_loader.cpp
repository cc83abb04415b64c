// Tests of the OBJ loader: normals (given, split, normalized, flat fallback), triangulation, errors.
#include "scenes/obj_loader.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <unistd.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::scenes {
namespace {

glm::dvec3 at(const Mesh& mesh, unsigned index) { return glm::dvec3(mesh.positions[index]); }

glm::dvec3 geometricNormal(const Mesh& mesh, const glm::uvec3& t) {
    return glm::cross(at(mesh, t[1]) - at(mesh, t[0]), at(mesh, t[2]) - at(mesh, t[0]));
}

double area(const Mesh& mesh) {
    double sum = 0.0;
    for (const glm::uvec3& t : mesh.triangles) sum += 0.5 * glm::length(geometricNormal(mesh, t));
    return sum;
}

double signedVolume(const Mesh& mesh) {
    double sum = 0.0;
    for (const glm::uvec3& t : mesh.triangles)
        sum += glm::dot(at(mesh, t[0]), glm::cross(at(mesh, t[1]), at(mesh, t[2])));
    return sum / 6.0;
}

// The unit cube [0, 1]^3: its corners, its outward normals, and its faces
// counter-clockwise seen from outside as 1-based indices (the normal's index last).
const char* const cubeVertices =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
const char* const cubeNormals = "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 1 0 0\nvn 0 1 0\nvn -1 0 0\n";
const int cubeFaces[6][5] = {{1, 4, 3, 2, 1}, {5, 6, 7, 8, 2}, {1, 2, 6, 5, 3},
                             {2, 3, 7, 6, 4}, {3, 4, 8, 7, 5}, {4, 1, 5, 8, 6}};

std::string cubeObj(bool withNormals) {
    std::ostringstream obj;
    obj << "# unit cube\n" << cubeVertices;
    if (withNormals) obj << cubeNormals;
    for (const auto& face : cubeFaces) {
        obj << "f";
        for (int k = 0; k < 4; ++k) {
            obj << " " << face[k];
            if (withNormals) obj << "//" << face[4];
        }
        obj << "\n";
    }
    return obj.str();
}

// A regular polygon of m corners on the unit circle in the z = 0 plane, as one face.
std::string regularPolygon(int m) {
    std::ostringstream obj;
    obj.precision(9);
    for (int k = 0; k < m; ++k) {
        const double angle = 2.0 * std::numbers::pi * k / m;
        obj << "v " << std::cos(angle) << " " << std::sin(angle) << " 0\n";
    }
    obj << "f";
    for (int k = 1; k <= m; ++k) obj << " " << k;
    obj << "\n";
    return obj.str();
}

class ObjLoader : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (std::filesystem::temp_directory_path() / "shadecheck-obj-XXXXXX").string();
        ASSERT_NE(mkdtemp(pattern.data()), nullptr);
        folder = pattern;
    }
    void TearDown() override {
        std::error_code ignored;
        std::filesystem::permissions(folder, std::filesystem::perms::owner_all, ignored);
        std::filesystem::remove_all(folder, ignored);
    }

    std::filesystem::path write(const std::string& name, const std::string& text) {
        const std::filesystem::path path = folder / name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }

    // The ObjError thrown for this file's text, or "" if none was.
    std::string errorFor(const std::string& text) {
        const std::filesystem::path path = write("bad.obj", text);
        try {
            loadObj(path);
        } catch (const ObjError& error) {
            EXPECT_EQ(error.path(), path);
            const std::string message = error.what();
            EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
            return message;
        }
        ADD_FAILURE() << "no ObjError for:\n" << text;
        return "";
    }

    std::filesystem::path folder;
};

TEST_F(ObjLoader, CubeWithNormalsSplitsEachCornerPerFace) {
    const Mesh mesh = loadObj(write("cube.obj", cubeObj(true)));
    EXPECT_EQ(mesh.triangleCount(), 12u);
    EXPECT_EQ(mesh.positions.size(), 24u);  // 8 corners, each with 3 face normals
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 normal(mesh.normals[t[0]]);
        EXPECT_EQ(mesh.normals[t[1]], mesh.normals[t[0]]);
        EXPECT_EQ(mesh.normals[t[2]], mesh.normals[t[0]]);
        // Counter-clockwise seen from outside: the winding's normal is the file's.
        EXPECT_LT(glm::length(glm::normalize(geometricNormal(mesh, t)) - normal), 1e-12);
    }
    EXPECT_NEAR(signedVolume(mesh), 1.0, 1e-12);
    EXPECT_NEAR(area(mesh), 6.0, 1e-12);
}

TEST_F(ObjLoader, FacesWithoutNormalsGetTheirFaceNormal) {
    const Mesh mesh = loadObj(write("flat.obj", cubeObj(false)));
    EXPECT_EQ(mesh.triangleCount(), 12u);
    // The two triangles of a face share its normal, so its four corners: 6 x 4.
    EXPECT_EQ(mesh.positions.size(), 24u);
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 face = glm::normalize(geometricNormal(mesh, t));
        for (int k = 0; k < 3; ++k) EXPECT_LT(glm::length(glm::dvec3(mesh.normals[t[k]]) - face), 1e-7);
    }
    EXPECT_NEAR(signedVolume(mesh), 1.0, 1e-12);
}

TEST_F(ObjLoader, ConcavePolygonsAreTriangulatedInside) {
    // An arrowhead whose notch is corner 2: the fan from corner 1, (1 2 3) (1 3 4),
    // would put its first triangle outside the polygon, clockwise. Area 1.2.
    const Mesh arrow = loadObj(write("arrow.obj", "v 0 0 0\nv 1 0.8 0\nv 2 0 0\nv 1 2 0\nf 1 2 3 4\n"));
    ASSERT_EQ(arrow.triangleCount(), 2u);
    for (const glm::uvec3& t : arrow.triangles) EXPECT_GT(geometricNormal(arrow, t).z, 0.0);
    EXPECT_NEAR(area(arrow), 1.2, 1e-6);
    // An L-shaped hexagon of area 3, in the plane x = 1 and facing +x.
    const Mesh ell = loadObj(write("ell.obj", "v 1 0 0\nv 1 2 0\nv 1 2 1\nv 1 1 1\nv 1 1 2\nv 1 0 2\nf 1 2 3 4 5 6\n"));
    ASSERT_EQ(ell.triangleCount(), 4u);
    for (const glm::uvec3& t : ell.triangles) {
        EXPECT_GT(geometricNormal(ell, t).x, 0.0);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(ell.normals[t[k]], glm::vec3(1.0f, 0.0f, 0.0f));
    }
    EXPECT_NEAR(area(ell), 3.0, 1e-6);
}

TEST_F(ObjLoader, LargeConvexPolygonBecomesAFan) {
    // A regular 200-gon in the z = 0 plane: 198 triangles, area (m/2) sin(2 pi / m).
    const int m = 200;
    const Mesh mesh = loadObj(write("disk.obj", regularPolygon(m)));
    ASSERT_EQ(mesh.triangleCount(), static_cast<std::size_t>(m - 2));
    for (const glm::uvec3& t : mesh.triangles) EXPECT_GT(geometricNormal(mesh, t).z, 0.0);
    EXPECT_NEAR(area(mesh), 0.5 * m * std::sin(2.0 * std::numbers::pi / m), 1e-5);
}

TEST_F(ObjLoader, RelativeIndicesCountBackFromTheLastDefinition) {
    const Mesh absolute = loadObj(write("absolute.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n"));
    const Mesh relative =
        loadObj(write("relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf -3//-1 -2//-1 -1//-1\n"));
    EXPECT_EQ(relative.positions, absolute.positions);
    EXPECT_EQ(relative.normals, absolute.normals);
    EXPECT_EQ(relative.triangles, absolute.triangles);
    // Relative to the vertices defined so far, not to the whole file.
    const Mesh later = loadObj(write("later.obj", "v 9 9 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\n"));
    ASSERT_EQ(later.triangleCount(), 1u);
    EXPECT_EQ(later.positions[later.triangles[0][0]], glm::vec3(0.0f, 0.0f, 0.0f));
    EXPECT_EQ(later.positions[later.triangles[0][2]], glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST_F(ObjLoader, NormalsAreNormalizedAndZeroOnesFallBackToTheFaceNormal) {
    // Corner 1's normal is (0, 0, 5), corner 2's (0, 0, 0), corner 3's (0, 3, 4).
    const Mesh mesh = loadObj(write("normals.obj",
                                    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 5\nvn 0 0 0\nvn 0 3 4\nf 1//1 2//2 3//3\n"));
    ASSERT_EQ(mesh.triangleCount(), 1u);
    const glm::uvec3 t = mesh.triangles[0];
    EXPECT_EQ(mesh.normals[t[0]], glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(mesh.normals[t[1]], glm::vec3(0.0f, 0.0f, 1.0f));  // the face's
    EXPECT_LT(glm::length(mesh.normals[t[2]] - glm::vec3(0.0f, 0.6f, 0.8f)), 1e-7f);
    // A zero normal on a face that does not face +z: the fallback is the face's normal,
    // not the neighbours'.
    const Mesh tilted = loadObj(write("tilted.obj", "v 0 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 0\nf 1//1 2//1 3//1\n"));
    for (const glm::vec3& normal : tilted.normals) EXPECT_EQ(normal, glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST_F(ObjLoader, ZeroAreaTrianglesWithoutNormalsAreLeftOut) {
    const Mesh mesh = loadObj(write("sliver.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n"));
    ASSERT_EQ(mesh.triangleCount(), 1u);
    EXPECT_EQ(mesh.positions.size(), 3u);
    // With normals from the file it is kept: it has something to be shaded with.
    const Mesh kept = loadObj(write("kept.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nvn 0 0 1\nf 1//1 2//1 3//1\n"));
    EXPECT_EQ(kept.triangleCount(), 1u);
}

TEST_F(ObjLoader, MaterialsAndTextureCoordinatesAreIgnored) {
    const Mesh mesh = loadObj(write("materials.obj", "mtllib missing.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                     "vt 0 0\nvt 1 0\nvt 0 1\ng part\nf 1/1 2/2 3/3\n"));
    ASSERT_EQ(mesh.triangleCount(), 1u);
    EXPECT_EQ(mesh.normals[0], glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST_F(ObjLoader, MissingFileNamesThePath) {
    const std::filesystem::path path = folder / "nowhere.obj";
    try {
        loadObj(path);
        FAIL() << "no error";
    } catch (const ObjError& error) {
        EXPECT_EQ(std::string(error.what()), path.string() + ": no such file");
        EXPECT_EQ(error.path(), path);
    }
    EXPECT_THROW(loadObj(folder), ObjError);  // a directory
}

TEST_F(ObjLoader, UnreadableFileNamesThePath) {
    if (geteuid() == 0) GTEST_SKIP() << "root reads any file";
    const std::filesystem::path path = write("locked.obj", cubeObj(true));
    std::filesystem::permissions(path, std::filesystem::perms::none);
    try {
        loadObj(path);
        FAIL() << "no error";
    } catch (const ObjError& error) {
        EXPECT_EQ(std::string(error.what()).rfind(path.string() + ": cannot be read (", 0), 0u) << error.what();
    }
}

TEST_F(ObjLoader, MalformedFilesNameThePathAndTheProblem) {
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"),
              (folder / "bad.obj").string() + ": face 1 has vertex index 9, but the file defines 3 vertices");
    EXPECT_NE(errorFor("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf -1 -2 -4\n")
                  .find("face 2 has a relative vertex index that reaches before the first one"),
              std::string::npos);
    EXPECT_NE(errorFor("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n")
                  .find("face 1 has normal index 2, but the file defines 1 normal"),
              std::string::npos);
    EXPECT_NE(errorFor("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n").find("tinyobjloader: Failed parse `f' line"),
              std::string::npos);
    EXPECT_NE(errorFor("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\nf 1 2 3\n").find("fewer than 3 corners"), std::string::npos);
    EXPECT_NE(errorFor("v 1e40 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").find("vertex 1 is not finite"), std::string::npos);
    EXPECT_NE(errorFor("# nothing\nv 0 0 0\n").find("no triangles"), std::string::npos);
    EXPECT_NE(errorFor("").find("no triangles"), std::string::npos);
    EXPECT_NE(errorFor("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n").find("no triangles"), std::string::npos);
}

TEST_F(ObjLoader, FacesOfMoreThan255CornersAreRefused) {
    // tinyobjloader counts a face's corners in an unsigned char.
    EXPECT_NE(errorFor(regularPolygon(300) + "f 1 2 3\n").find("more than 255 corners"), std::string::npos);
    EXPECT_EQ(loadObj(write("255.obj", regularPolygon(255))).triangleCount(), 253u);
}

}  // namespace
}  // namespace shadecheck::scenes
