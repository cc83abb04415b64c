#include "scenes/parser.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "scenes/camera.h"
#include "scenes/command_reader.h"
#include "scenes/dialect.h"
#include "scenes/float_checks.h"
#include "scenes/lexer.h"
#include "scenes/obj_loader.h"
#include "scenes/tessellation.h"
#include "scenes/teapot.h"

namespace shadecheck::scenes {

namespace {

// Shapes whose mesh depends on the tessellation level, which is known only at the end.
struct DeferredShape {
    std::size_t objectIndex;
    float teapotSize;  // 0 for spheres
};

// glm::normalize in float where v's squared length is safely inside float's range (so
// ordinary inputs give the same bits as ever), in double where it would underflow or
// overflow. v must be nonzero and finite.
glm::vec3 normalized(glm::vec3 v) {
    if (lengthProblem(v) == LengthProblem::none) return glm::normalize(v);
    return glm::vec3(glm::normalize(glm::dvec3(v)));
}

// The argument (0, 1 or 2) with the largest magnitude: the one to blame for an overflow.
int largestMagnitude(glm::vec3 v) {
    glm::vec3 a = glm::abs(v);
    return a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
}

class SceneParser {
public:
    SceneParser(std::string file, std::filesystem::path baseDirectory, const ParseOptions& options)
        : file(std::move(file)), baseDirectory(std::move(baseDirectory)), options(options) {}

    Scene parse(std::string_view text) {
        std::vector<Line> lines = splitLines(text);
        dialect = decideDialect(lines, options.dialect);
        scene.sourceName = file;
        scene.dialect = dialect.dialect;
        scene.dialectSource = dialect.source;
        scene.dialectReason = dialect.reason;
        if (scene.dialect == Dialect::hw3) material.ambient = glm::vec3(0.2f);

        if (lines.empty()) {
            throw SceneError({file, 1, 1}, "empty scene: expected 'size width height' first");
        }
        // One pass in line order, so the error reported is always the earliest one.
        for (std::size_t i = 0; i < lines.size(); ++i) readLine(lines[i], i == 0);
        finish(lastLineNumber(text));
        return std::move(scene);
    }

private:
    void readLine(const Line& line, bool first) {
        CommandReader reader(line, file);
        std::string_view command = line.command();
        if (command == "dialect") {
            readDialect(reader, first);
            return;
        }
        auto handler = handlers().find(command);
        if (handler == handlers().end()) reader.failAt(-1, "unknown command " + quoted(command));
        if (command != "size" && !sizeLine) {
            reader.failAt(-1, quoted(command) + " before 'size': a scene must start with 'size width height'");
        }
        checkDialect(line, dialect, file);
        (this->*handler->second)(reader);
    }

    // Applied by decideDialect already; here only checked.
    void readDialect(CommandReader& reader, bool first) {
        if (!first) reader.failAt(-1, "'dialect' must come before any other command");
        reader.expectArguments({"hw2|hw3"}, false);
        if (reader.word(0) != "hw2" && reader.word(0) != "hw3") {
            reader.failAt(0, "'dialect' takes hw2 or hw3, got " + reader.quotedWord(0));
        }
    }

    using Handler = void (SceneParser::*)(CommandReader&);
    static const std::map<std::string_view, Handler>& handlers() {
        static const std::map<std::string_view, Handler> table = {
            {"size", &SceneParser::readSize},
            {"camera", &SceneParser::readCamera},
            {"translate", &SceneParser::readTranslate},
            {"rotate", &SceneParser::readRotate},
            {"scale", &SceneParser::readScale},
            {"pushTransform", &SceneParser::readPush},
            {"popTransform", &SceneParser::readPop},
            {"ambient", &SceneParser::readMaterialColor},
            {"diffuse", &SceneParser::readMaterialColor},
            {"specular", &SceneParser::readMaterialColor},
            {"emission", &SceneParser::readMaterialColor},
            {"shininess", &SceneParser::readShininess},
            {"output", &SceneParser::readOutput},
            {"maxverts", &SceneParser::readAllocationHint},
            {"maxvertnorms", &SceneParser::readAllocationHint},
            {"light", &SceneParser::readHomogeneousLight},
            {"directional", &SceneParser::readDirectional},
            {"point", &SceneParser::readPoint},
            {"spot", &SceneParser::readSpot},
            {"attenuation", &SceneParser::readAttenuation},
            {"sphere", &SceneParser::readSphere},
            {"cube", &SceneParser::readCube},
            {"teapot", &SceneParser::readTeapot},
            {"obj", &SceneParser::readObj},
            {"vertex", &SceneParser::readVertex},
            {"vertexnormal", &SceneParser::readVertexNormal},
            {"tri", &SceneParser::readTri},
            {"trinormal", &SceneParser::readTri},
            {"maxdepth", &SceneParser::readMaxDepth},
            {"shading", &SceneParser::readShading},
            {"tessellation", &SceneParser::readTessellation},
            {"shadows", &SceneParser::readShadows},
            {"expect", &SceneParser::readExpect},
        };
        return table;
    }

    // --- image and camera ------------------------------------------------------

    void readSize(CommandReader& reader) {
        if (sizeLine) reader.failAt(-1, "second 'size' (the first is at line " + std::to_string(sizeLine) + ")");
        reader.expectArguments({"width", "height"});
        scene.width = static_cast<int>(reader.integer(0, 1, maxImageSide));
        scene.height = static_cast<int>(reader.integer(1, 1, maxImageSide));
        if (static_cast<long long>(scene.width) * scene.height > maxImagePixels) {
            reader.failAt(0, "image of " + std::to_string(scene.width) + " x " + std::to_string(scene.height) +
                                 " pixels is larger than the limit of " + std::to_string(maxImagePixels) + " pixels");
        }
        sizeLine = reader.at(-1).line;
    }

    void readCamera(CommandReader& reader) {
        if (cameraLine) reader.failAt(-1, "second 'camera' (the first is at line " + std::to_string(cameraLine) + ")");
        reader.expectArguments({"fromx", "fromy", "fromz", "atx", "aty", "atz", "upx", "upy", "upz", "fovy"});
        glm::vec3 eye = reader.vec3(0);
        glm::vec3 center = reader.vec3(3);
        glm::vec3 up = reader.vec3(6);
        float fovy = reader.number(9);
        // Checked in float, as glm::lookAt computes them: f = normalize(at - from),
        // s = normalize(cross(f, up)); a zero or unrepresentable f or s makes the view NaN.
        glm::vec3 forward = center - eye;
        if (eye == center) {
            reader.failAt(3, "'camera' from and at are the same point, expected a view direction (at - from) that is not zero");
        }
        if (LengthProblem problem = lengthProblem(forward); problem != LengthProblem::none) {
            reader.failAt(3, "'camera' from and at are " + shortNumber(glm::distance(glm::dvec3(eye), glm::dvec3(center))) +
                                 " apart, too " + (problem == LengthProblem::tooShort ? "close" : "far") +
                                 " for a 32-bit float view direction, expected a distance between " +
                                 shortNumber(minVectorLength) + " and " + shortNumber(maxVectorLength));
        }
        if (up == glm::vec3(0.0f)) {
            reader.failAt(6, "'camera' up vector is zero, expected a direction that is not parallel to the view direction");
        }
        if (LengthProblem problem = lengthProblem(up); problem != LengthProblem::none) {
            reader.failAt(6, "'camera' up vector has length " + shortNumber(lengthOf(up)) + ", too " +
                                 (problem == LengthProblem::tooShort ? "short" : "long") +
                                 " to normalize in 32-bit float, expected a length between " +
                                 shortNumber(minVectorLength) + " and " + shortNumber(maxVectorLength));
        }
        glm::vec3 side = glm::cross(glm::normalize(forward), up);
        // sin(angle between up and the view direction) below 1e-6: float rounding would
        // decide the image's roll.
        if (lengthOf(side) < 1e-6 * lengthOf(up) || lengthProblem(side) != LengthProblem::none) {
            reader.failAt(6, "'camera' up vector is parallel to the view direction (at - from), so the image's roll "
                             "is undefined, expected an up vector at an angle to it");
        }
        if (!(fovy > 0.0f && fovy < 180.0f)) {
            reader.failAt(9, "'camera' fovy must be between 0 and 180 degrees (exclusive), got " + reader.quotedWord(9));
        }
        scene.camera.eye = eye;
        scene.camera.center = center;
        scene.camera.up = up;
        scene.camera.fovyDegrees = fovy;
        cameraLine = reader.at(-1).line;
        fovyLocation = reader.at(9);
    }

    // --- transforms: each right-multiplies the current matrix (M = M * T), as GL ---

    void readTranslate(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z"});
        glm::vec3 offset = reader.vec3(0);
        glm::mat4 moved = glm::translate(transform(), offset);
        if (!isFinite(moved[3])) {
            reader.failAt(largestMagnitude(offset), "'translate' moves the current transform's origin beyond the 32-bit "
                                                    "float range, expected offsets that keep it below 3.4e38");
        }
        transform() = moved;
    }

    void readRotate(CommandReader& reader) {
        reader.expectArguments({"axisx", "axisy", "axisz", "degrees"});
        glm::vec3 axis = reader.vec3(0);
        if (axis == glm::vec3(0.0f)) reader.failAt(0, "'rotate' axis is zero");
        // glm::rotate is glRotate: counter-clockwise by `degrees` about the (normalized) axis.
        transform() = glm::rotate(transform(), glm::radians(reader.number(3)), normalized(axis));
    }

    // The transform's inverse transpose carries normals (N' = (M^-1)^T N), so M must stay
    // invertible in float, and N' must stay normalizable: M may stretch or shrink by at
    // most maxVectorLength in all (a bound on both singular values).
    void readScale(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z"});
        glm::vec3 factors = reader.vec3(0);
        for (int i = 0; i < 3; ++i) {
            if (factors[i] != 0.0f) continue;
            std::string zero = reader.decimal(i) == 0.0 ? "0" : reader.quotedWord(i) + " (0 as a 32-bit float)";
            reader.failAt(i, "'scale' by " + zero + " makes the transform singular: normals, carried by its inverse "
                                 "transpose, would be NaN, expected a nonzero factor");
        }
        glm::mat4 scaled = glm::scale(transform(), factors);
        Stretch stretch = stretchOf(scaled);
        glm::vec3 magnitude = glm::abs(factors);
        if (!(stretch.most <= maxVectorLength)) {
            reader.failAt(largestMagnitude(factors), "'scale' makes the current transform stretch by more than " +
                                                         shortNumber(maxVectorLength) +
                                                         ", too much for 32-bit float positions and normals, expected "
                                                         "the scales in effect to multiply to at most that");
        }
        if (stretch.least < minVectorLength) {
            int smallest = magnitude.x <= magnitude.y && magnitude.x <= magnitude.z ? 0 : (magnitude.y <= magnitude.z ? 1 : 2);
            reader.failAt(smallest, "'scale' makes the current transform nearly singular (it shrinks by more than " +
                                        shortNumber(1.0 / minVectorLength) +
                                        "), so its normal matrix would overflow 32-bit float, expected the scales in "
                                        "effect to multiply to at least " + shortNumber(minVectorLength));
        }
        transform() = scaled;
    }

    void readPush(CommandReader& reader) {
        reader.expectArguments({});
        stack.push_back(stack.back());
    }

    void readPop(CommandReader& reader) {
        reader.expectArguments({});
        if (stack.size() == 1) reader.failAt(-1, "'popTransform' with an empty stack (no matching 'pushTransform')");
        stack.pop_back();
    }

    glm::mat4& transform() { return stack.back(); }

    // --- materials -------------------------------------------------------------

    void readMaterialColor(CommandReader& reader) {
        // hw2 colors carry an alpha, which the course reads and ignores.
        if (scene.dialect == Dialect::hw2) reader.expectArguments({"r", "g", "b", "a"});
        else reader.expectArguments({"r", "g", "b"});
        glm::vec3 value = reader.color(0);
        if (scene.dialect == Dialect::hw2) reader.number(3);
        std::string_view command = reader.word(-1);
        if (command == "ambient") material.ambient = value;
        else if (command == "diffuse") material.diffuse = value;
        else if (command == "specular") material.specular = value;
        else material.emission = value;
    }

    void readShininess(CommandReader& reader) {
        reader.expectArguments({"s"});
        material.shininess = reader.nonNegative(0);
    }

    // --- lights ------------------------------------------------------------------

    // hw2: `light x y z w r g b a`, fixed in world space (the modelling stack is ignored).
    void readHomogeneousLight(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z", "w", "r", "g", "b", "a"});
        glm::vec4 position(reader.vec3(0), reader.number(3));
        Light light;
        light.color = reader.color(4);
        reader.number(7);
        light.location = reader.at(-1);
        if (position.w == 0.0f) {
            checkDirection(reader, 0, glm::vec3(position), "'light' with w = 0 is directional: its direction",
                           "a nonzero x y z towards the light", false);
            light.type = LightType::directional;
            light.direction = glm::vec3(position);
        } else {
            light.type = LightType::point;
            light.position = glm::vec3(position) / position.w;
            if (!isFinite(light.position)) {
                reader.failAt(3, "'light' position (x y z) / w is beyond the 32-bit float range, expected w farther "
                                 "from 0 or a smaller x y z");
            }
        }
        worldLights.push_back(light);
    }

    // hw3 lights take the transform current when they are declared.
    void readDirectional(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z", "r", "g", "b"});
        glm::vec3 direction = reader.vec3(0);
        const std::string what = "'directional' direction";
        const std::string expected = "a nonzero vector towards the light";
        checkDirection(reader, 0, direction, what, expected, false);
        Light light;
        light.type = LightType::directional;
        light.direction = glm::vec3(transform() * glm::vec4(direction, 0.0f));
        checkDirection(reader, 0, light.direction, what, expected, true);
        light.color = reader.color(3);
        light.location = reader.at(-1);
        worldLights.push_back(light);
    }

    void readPoint(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z", "r", "g", "b"});
        Light light;
        light.type = LightType::point;
        light.position = transformedPosition(reader, 0, "'point' position");
        light.color = reader.color(3);
        light.attenuation = attenuation;  // latched now: a later 'attenuation' does not change it
        light.location = reader.at(-1);
        worldLights.push_back(light);
    }

    void readSpot(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z", "dx", "dy", "dz", "cutoff_degrees", "exponent", "r", "g", "b"});
        glm::vec3 direction = reader.vec3(3);
        const std::string what = "'spot' direction";
        const std::string expected = "a nonzero vector along the beam";
        checkDirection(reader, 3, direction, what, expected, false);
        float cutoff = reader.number(6);
        if (!(cutoff > 0.0f && cutoff <= 90.0f)) {
            reader.failAt(6, "'spot' cutoff_degrees must be in (0, 90], got " + reader.quotedWord(6));
        }
        Light light;
        light.type = LightType::spot;
        light.position = reader.vec3(0);
        light.direction = direction;
        if (scene.dialect == Dialect::hw3) {
            light.position = transformedPosition(reader, 0, "'spot' position");
            light.direction = glm::vec3(transform() * glm::vec4(direction, 0.0f));
            checkDirection(reader, 3, light.direction, what, expected, true);
        }
        light.spotCutoffDegrees = cutoff;
        light.spotExponent = reader.nonNegative(7);
        light.color = reader.color(8);
        light.attenuation = attenuation;
        light.location = reader.at(-1);
        worldLights.push_back(light);
    }

    // The engines normalize light directions in float: a zero vector, or one whose squared
    // length underflows or overflows, would give NaN or a zero vector.
    void checkDirection(const CommandReader& reader, int first, glm::vec3 direction, const std::string& what,
                        const std::string& expected, bool transformed) {
        LengthProblem problem = lengthProblem(direction);
        if (problem == LengthProblem::none) return;
        std::string under = transformed ? " under the current transform" : "";
        if (problem == LengthProblem::zero) reader.failAt(first, what + " is zero" + under + ", expected " + expected);
        reader.failAt(first, what + " has length " + shortNumber(lengthOf(direction)) + under + ", too " +
                                 (problem == LengthProblem::tooShort ? "short" : "long") +
                                 " to normalize in 32-bit float, expected a length between " +
                                 shortNumber(minVectorLength) + " and " + shortNumber(maxVectorLength));
    }

    glm::vec3 transformedPosition(const CommandReader& reader, int first, const std::string& what) {
        glm::vec3 position = glm::vec3(transform() * glm::vec4(reader.vec3(first), 1.0f));
        if (!isFinite(position)) {
            reader.failAt(first, what + " under the current transform is beyond the 32-bit float range, expected "
                                        "coordinates that stay below 3.4e38");
        }
        return position;
    }

    // 1/(c0 + c1 d + c2 d^2) over d >= 0: with every coefficient >= 0 the denominator is
    // smallest at d = 0, where it is c0. A negative coefficient lets it reach 0 or go
    // negative at some distance; 0 0 0 divides by zero everywhere. c0 = 0 with c1 or c2
    // > 0 is physical (inverse-square falloff) and stays legal: only a light exactly on
    // a surface point (d = 0) is singular, which the shading formula must handle.
    void readAttenuation(CommandReader& reader) {
        static constexpr const char* names[] = {"c0", "c1", "c2"};
        reader.expectArguments({"c0", "c1", "c2"});
        glm::vec3 value = reader.vec3(0);
        for (int i = 0; i < 3; ++i) {
            if (value[i] < 0.0f) {
                reader.failAt(i, std::string("'attenuation' ") + names[i] + " is negative (" + reader.quotedWord(i) +
                                     "): the denominator c0 + c1 d + c2 d^2 could reach 0 or go negative, expected " +
                                     names[i] + " >= 0");
            }
        }
        if (value == glm::vec3(0.0f)) {
            bool written = reader.decimal(0) == 0.0 && reader.decimal(1) == 0.0 && reader.decimal(2) == 0.0;
            reader.failAt(0, std::string("'attenuation' ") + (written ? "0 0 0" : "rounds to 0 0 0 in 32-bit float and") +
                                 " divides by zero at every distance, expected at least one coefficient greater than 0");
        }
        // The largest attenuation is 1/c0; past float's range it is infinite light.
        if (value[0] > 0.0f && !std::isfinite(1.0f / value[0])) {
            reader.failAt(0, "'attenuation' c0 " + reader.quotedWord(0) +
                                 " is so small that 1/c0 overflows 32-bit float, expected 0 or at least 3e-39");
        }
        attenuation = value;
    }

    // --- objects -----------------------------------------------------------------

    Object& addObject(CommandReader& reader, ShapeKind kind) {
        Object object;
        object.id = static_cast<int>(scene.objects.size());
        object.kind = kind;
        object.model = transform();
        object.material = material;
        object.location = reader.at(-1);
        scene.objects.push_back(std::move(object));
        return scene.objects.back();
    }

    void readSphere(CommandReader& reader) {
        AnalyticSphere sphere;
        if (scene.dialect == Dialect::hw2) {
            reader.expectArguments({"size"});
            sphere.radius = reader.positive(0);
        } else {
            reader.expectArguments({"x", "y", "z", "r"});
            sphere.center = reader.vec3(0);
            sphere.radius = reader.positive(3);
        }
        addObject(reader, ShapeKind::sphere).sphere = sphere;
        deferred.push_back({scene.objects.size() - 1, 0.0f});
    }

    void readCube(CommandReader& reader) {
        reader.expectArguments({"size"});
        float size = reader.positive(0);
        addObject(reader, ShapeKind::cube).mesh = tessellateCube(size);
    }

    void readTeapot(CommandReader& reader) {
        reader.expectArguments({"size"});
        float size = reader.positive(0);
        addObject(reader, ShapeKind::teapot).teapotSize = size;
        deferred.push_back({scene.objects.size() - 1, size});
    }

    void readObj(CommandReader& reader) {
        reader.expectArguments({"file"}, false);
        std::filesystem::path path = baseDirectory / std::string(reader.word(0));
        Mesh mesh;
        try {
            mesh = loadObj(path);
        } catch (const ObjError& error) {
            reader.failAt(0, std::string("'obj': ") + error.what());
        }
        addObject(reader, ShapeKind::obj).mesh = std::move(mesh);
    }

    void readVertex(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z"});
        vertices.push_back(reader.vec3(0));
    }

    void readVertexNormal(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z", "nx", "ny", "nz"});
        normalVertices.push_back(reader.vec3(0));
        vertexNormals.push_back(reader.vec3(3));
    }

    // `tri` indexes the vertex pile and gets its face normal; `trinormal` indexes the
    // vertexnormal pile and interpolates its normals. Both take the transform current
    // at this line. Consecutive triangles with the same transform and material form
    // one object, as one GL draw call would.
    void readTri(CommandReader& reader) {
        reader.expectArguments({"i", "j", "k"});
        bool withNormals = reader.word(-1) == "trinormal";
        const std::vector<glm::vec3>& pile = withNormals ? normalVertices : vertices;
        glm::uvec3 index;
        for (int i = 0; i < 3; ++i) {
            const long long size = static_cast<long long>(pile.size());
            long long value = 0;
            NumberError error = parseInteger(reader.word(i), value);
            if (error == NumberError::notANumber) reader.failAt(i, reader.quotedWord(i) + " is not a vertex index (an integer)");
            if (error != NumberError::none || value < 0 || value >= size) {
                reader.failAt(i, quoted(reader.word(-1)) + " index " + reader.quotedWord(i) + " is out of range: " +
                                     std::to_string(size) + " " + pileNoun(withNormals, size) + " defined so far" + (size > 0 ? " (0.." + std::to_string(size - 1) + ")" : ""));
            }
            index[i] = static_cast<unsigned>(value);
        }
        glm::vec3 p[3] = {pile[index[0]], pile[index[1]], pile[index[2]]};
        glm::vec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
        if (lengthProblem(face) == LengthProblem::none) {
            face = glm::normalize(face);
        } else {
            // Tiny or huge triangles: the float cross product underflows or overflows.
            glm::dvec3 q[3] = {glm::dvec3(p[0]), glm::dvec3(p[1]), glm::dvec3(p[2])};
            glm::dvec3 wide = glm::cross(q[1] - q[0], q[2] - q[0]);
            // A zero-area triangle covers no pixel centre and no ray hits it, so its normal
            // is never used for shading; it only has to be a unit vector.
            face = wide == glm::dvec3(0.0) ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(glm::normalize(wide));
        }

        Object* object = scene.objects.empty() ? nullptr : &scene.objects.back();
        if (!object || object->kind != ShapeKind::triangles || object->model != transform() ||
            object->material != material) {
            object = &addObject(reader, ShapeKind::triangles);
        }
        Mesh& mesh = object->mesh;
        auto first = static_cast<unsigned>(mesh.positions.size());
        for (int i = 0; i < 3; ++i) {
            glm::vec3 normal = face;
            if (withNormals) {
                glm::vec3 given = vertexNormals[index[i]];
                // Normals are normalized on input; a zero one falls back to the face normal.
                normal = given != glm::vec3(0.0f) ? normalized(given) : face;
            }
            mesh.positions.push_back(p[i]);
            mesh.normals.push_back(normal);
        }
        mesh.triangles.push_back({first, first + 1, first + 2});
    }

    static std::string pileNoun(bool normals, long long count) {
        if (normals) return count == 1 ? "vertexnormal" : "vertexnormals";
        return count == 1 ? "vertex" : "vertices";
    }

    void readMaxDepth(CommandReader& reader) {
        reader.expectArguments({"depth"});
        scene.maxDepth = static_cast<int>(reader.integer(0, 1, 100));
    }

    // --- shadecheck's own commands -----------------------------------------------

    void readShading(CommandReader& reader) {
        reader.expectArguments({"flat|gouraud|phong"}, false);
        auto mode = parseShadingMode(reader.word(0));
        if (!mode) reader.failAt(0, "'shading' takes flat, gouraud or phong, got " + reader.quotedWord(0));
        scene.shading = *mode;
    }

    void readTessellation(CommandReader& reader) {
        reader.expectArguments({"n"});
        tessellationLevel = static_cast<int>(reader.integer(0, 1, maxTessellationLevel));
    }

    void readShadows(CommandReader& reader) {
        reader.expectArguments({"on|off"}, false);
        std::string_view word = reader.word(0);
        if (word != "on" && word != "off") reader.failAt(0, "'shadows' takes on or off, got " + reader.quotedWord(0));
        shadows = word == "on";
    }

    void readExpect(CommandReader& reader) {
        reader.expectArguments({"MODE", "METRIC", "OP", "VALUE"}, false);
        auto mode = parseShadingMode(reader.word(0));
        if (!mode) reader.failAt(0, "'expect' MODE must be flat, gouraud or phong, got " + reader.quotedWord(0));
        // The gate's words are kept as written; verify reads them with compare's gate
        // grammar (scenes/expect.h).
        auto located = [&reader](int index) { return LocatedWord{std::string(reader.word(index)), reader.at(index)}; };
        scene.expectations.push_back({*mode, located(1), located(2), located(3), reader.at(-1)});
    }

    void readOutput(CommandReader& reader) {
        reader.expectArguments({"filename"}, false);
        scene.outputName = std::string(reader.word(0));
    }

    void readAllocationHint(CommandReader& reader) {
        reader.expectArguments({"n"});
        reader.integer(0, 0, std::numeric_limits<int>::max());  // read and ignored
    }

    // --- after the last line ---------------------------------------------------

    void finish(int lastLine) {
        if (!cameraLine) throw SceneError({file, lastLine, 1}, "the scene has no 'camera' command");
        // Command-line values are the caller's to validate; these are a second guard.
        if (options.width) scene.width = *options.width;
        if (options.height) scene.height = *options.height;
        if (scene.width < 1 || scene.height < 1 || scene.width > maxImageSide || scene.height > maxImageSide ||
            static_cast<long long>(scene.width) * scene.height > maxImagePixels) {
            throw std::invalid_argument("ParseOptions: image size out of range");
        }

        scene.tessellationLevel = options.tessellationLevel.value_or(tessellationLevel.value_or(defaultTessellationLevel));
        for (const DeferredShape& shape : deferred) {
            Object& object = scene.objects[shape.objectIndex];
            object.mesh = shape.teapotSize > 0.0f
                              ? tessellateTeapot(shape.teapotSize, scene.tessellationLevel)
                              : tessellateSphere(object.sphere->center, object.sphere->radius, scene.tessellationLevel);
        }

        Camera& camera = scene.camera;
        float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
        camera.view = glm::lookAt(camera.eye, camera.center, camera.up);
        Deepest deepest = checkObjectsInEyeSpace(camera.view);
        DepthRange range = chooseDepthRange(camera.view, scene.objects);
        camera.zNear = options.zNear.value_or(range.zNear);
        camera.zFar = options.zFar.value_or(range.zFar);
        camera.projection = glm::perspective(glm::radians(camera.fovyDegrees), aspect, camera.zNear, camera.zFar);
        checkProjection(deepest);

        // Lights to eye space by the view matrix, as the lecture's display code does.
        glm::mat3 viewRotation(camera.view);
        for (Light light : worldLights) {
            if (light.type != LightType::directional) {
                light.position = glm::vec3(camera.view * glm::vec4(light.position, 1.0f));
            }
            if (light.type != LightType::point) {
                light.declaredDirection = viewRotation * light.direction;
                light.direction = glm::normalize(light.declaredDirection);
            }
            // Directions were checked when read; a position can still leave float's range
            // when the camera's translation is added.
            if (!isFinite(light.position) || !isFinite(light.direction)) {
                note({light.location, "this " + std::string(toString(light.type)) +
                                          " light lies beyond the 32-bit float range in eye space, expected it and the "
                                          "camera well within 3.4e38 of each other"});
            }
            scene.lights.push_back(light);
        }
        if (finalError) throw *finalError;

        Effects& effects = scene.effects;
        for (const Light& light : scene.lights) {
            if (light.type != LightType::directional && light.isAttenuated()) effects.attenuation = true;
            if (light.type == LightType::spot) effects.spotLights = true;
        }
        effects.shadows = shadows.value_or(scene.dialect == Dialect::hw3);
        bool anySpecular = false;
        for (const Object& object : scene.objects) {
            if (object.material.specular != glm::vec3(0.0f)) anySpecular = true;
        }
        effects.reflection = scene.dialect == Dialect::hw3 && scene.maxDepth > 1 && anySpecular;
    }

    struct Deepest {
        const Object* object = nullptr;
        float depth = 0.0f;
    };

    // Every object's eye-space geometry must be finite. Returns the object reaching
    // deepest in front of the eye (to blame if the projection overflows), if any.
    Deepest checkObjectsInEyeSpace(const glm::mat4& view) {
        Deepest deepest;
        for (const Object& object : scene.objects) {
            glm::mat4 modelView = view * object.model;  // as chooseDepthRange computes it
            bool finite = true;
            auto check = [&](glm::vec3 point) {
                glm::vec3 eye(modelView * glm::vec4(point, 1.0f));
                finite = finite && isFinite(eye);
                if (-eye.z > deepest.depth) deepest = {&object, -eye.z};
            };
            for (glm::vec3 point : object.mesh.positions) check(point);
            if (object.sphere) {
                // The bounding box chooseDepthRange uses for the true surface.
                float r = object.sphere->radius;
                for (int corner = 0; corner < 8; ++corner) {
                    check(object.sphere->center + glm::vec3((corner & 1) ? r : -r, (corner & 2) ? r : -r, (corner & 4) ? r : -r));
                }
            }
            if (!finite) {
                note({object.location, "this " + std::string(toString(object.kind)) +
                                           " object lies beyond the 32-bit float range in eye space (under its "
                                           "transform and the camera), expected coordinates well within 3.4e38"});
            }
        }
        return deepest;
    }

    // gluPerspective in float: 1/(aspect tan(fovy/2)) overflows for a fovy below about
    // 3e-37 degrees (5e-33 for the tallest image), and 2 near far / (far - near) once
    // the scene reaches 1.3e19 deep (near <= far).
    void checkProjection(const Deepest& deepest) {
        const glm::mat4& projection = scene.camera.projection;
        if (!std::isfinite(projection[0][0]) || !std::isfinite(projection[1][1])) {
            note({fovyLocation, "'camera' fovy of " + shortNumber(scene.camera.fovyDegrees) +
                                    " degrees is so small that the 32-bit float projection overflows, expected a "
                                    "wider angle"});
        }
        if (std::isfinite(projection[2][2]) && std::isfinite(projection[3][2])) return;
        if (finalError) return;  // an object beyond float's range: already reported
        if (options.zNear || options.zFar || !deepest.object) {
            throw std::invalid_argument("ParseOptions: near and far give a non-finite projection");
        }
        note({deepest.object->location, "this " + std::string(toString(deepest.object->kind)) + " object reaches " +
                                            shortNumber(deepest.depth) +
                                            " deep in front of the eye, too deep for a 32-bit float projection (2 near "
                                            "far overflows), expected depths below 1e19"});
    }

    // The checks after the last line see the whole scene; of their errors the earliest
    // in the file is reported, as for the line-by-line ones.
    void note(SceneError error) {
        auto key = [](const SourceLocation& at) { return std::pair(at.line, at.column); };
        if (!finalError || key(error.location) < key(finalError->location)) finalError = std::move(error);
    }

    std::string file;
    std::filesystem::path baseDirectory;
    const ParseOptions& options;
    DialectDecision dialect;
    Scene scene;

    int sizeLine = 0;
    int cameraLine = 0;
    SourceLocation fovyLocation;  // blamed if the projection overflows (a tiny fovy)
    std::optional<SceneError> finalError;  // the earliest from the checks in finish()
    std::vector<glm::mat4> stack{glm::mat4(1.0f)};
    Material material;
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};
    std::vector<Light> worldLights;  // moved to eye space once the camera is known
    std::vector<glm::vec3> vertices;
    std::vector<glm::vec3> normalVertices;
    std::vector<glm::vec3> vertexNormals;
    std::vector<DeferredShape> deferred;
    std::optional<int> tessellationLevel;
    std::optional<bool> shadows;
};

}  // namespace

Scene parseSceneText(std::string_view text, const std::string& sourceName,
                     const std::filesystem::path& baseDirectory, const ParseOptions& options) {
    return SceneParser(sourceName, baseDirectory, options).parse(text);
}

Scene parseSceneFile(const std::filesystem::path& path, const ParseOptions& options) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) {
        throw SceneError({path.string(), 0, 0}, "is a directory, not a scene file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError({path.string(), 0, 0}, "cannot open the scene file");
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) throw SceneError({path.string(), 0, 0}, "cannot read the scene file");
    return parseSceneText(content.str(), path.string(), path.parent_path(), options);
}

}  // namespace shadecheck::scenes
