#include "scenes/parser.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

#include "scenes/camera.h"
#include "scenes/command_reader.h"
#include "scenes/dialect.h"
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
        if (eye == center) reader.failAt(3, "'camera' looks at its own position: from and at are the same point");
        if (up == glm::vec3(0.0f)) reader.failAt(6, "'camera' up vector is zero");
        glm::vec3 forward = glm::normalize(center - eye);
        if (glm::length(glm::cross(forward, glm::normalize(up))) < 1e-6f) {
            reader.failAt(6, "'camera' up vector is parallel to the view direction");
        }
        if (!(fovy > 0.0f && fovy < 180.0f)) {
            reader.failAt(9, "'camera' fovy must be between 0 and 180 degrees (exclusive), got " + reader.quotedWord(9));
        }
        scene.camera.eye = eye;
        scene.camera.center = center;
        scene.camera.up = up;
        scene.camera.fovyDegrees = fovy;
        cameraLine = reader.at(-1).line;
    }

    // --- transforms: each right-multiplies the current matrix (M = M * T), as GL ---

    void readTranslate(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z"});
        transform() = glm::translate(transform(), reader.vec3(0));
    }

    void readRotate(CommandReader& reader) {
        reader.expectArguments({"axisx", "axisy", "axisz", "degrees"});
        glm::vec3 axis = reader.vec3(0);
        if (axis == glm::vec3(0.0f)) reader.failAt(0, "'rotate' axis is zero");
        // glm::rotate is glRotate: counter-clockwise by `degrees` about the (normalized) axis.
        transform() = glm::rotate(transform(), glm::radians(reader.number(3)), glm::normalize(axis));
    }

    void readScale(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z"});
        glm::vec3 factors = reader.vec3(0);
        for (int i = 0; i < 3; ++i) {
            // A zero factor makes the matrix singular: no inverse transpose for normals.
            if (factors[i] == 0.0f) reader.failAt(i, "'scale' by 0 makes the transform singular");
        }
        transform() = glm::scale(transform(), factors);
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
            if (glm::vec3(position) == glm::vec3(0.0f)) reader.failAt(0, "'light' with w = 0 needs a nonzero direction");
            light.type = LightType::directional;
            light.direction = glm::vec3(position);
        } else {
            light.type = LightType::point;
            light.position = glm::vec3(position) / position.w;
        }
        worldLights.push_back(light);
    }

    // hw3 lights take the transform current when they are declared.
    void readDirectional(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z", "r", "g", "b"});
        glm::vec3 direction = reader.vec3(0);
        if (direction == glm::vec3(0.0f)) reader.failAt(0, "'directional' direction is zero");
        Light light;
        light.type = LightType::directional;
        light.direction = glm::vec3(transform() * glm::vec4(direction, 0.0f));
        light.color = reader.color(3);
        light.location = reader.at(-1);
        worldLights.push_back(light);
    }

    void readPoint(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z", "r", "g", "b"});
        Light light;
        light.type = LightType::point;
        light.position = glm::vec3(transform() * glm::vec4(reader.vec3(0), 1.0f));
        light.color = reader.color(3);
        light.attenuation = attenuation;  // latched now: a later 'attenuation' does not change it
        light.location = reader.at(-1);
        worldLights.push_back(light);
    }

    void readSpot(CommandReader& reader) {
        reader.expectArguments({"x", "y", "z", "dx", "dy", "dz", "cutoff_degrees", "exponent", "r", "g", "b"});
        glm::vec3 direction = reader.vec3(3);
        if (direction == glm::vec3(0.0f)) reader.failAt(3, "'spot' direction is zero");
        float cutoff = reader.number(6);
        if (!(cutoff > 0.0f && cutoff <= 90.0f)) {
            reader.failAt(6, "'spot' cutoff_degrees must be in (0, 90], got " + reader.quotedWord(6));
        }
        Light light;
        light.type = LightType::spot;
        light.position = reader.vec3(0);
        light.direction = direction;
        if (scene.dialect == Dialect::hw3) {
            light.position = glm::vec3(transform() * glm::vec4(light.position, 1.0f));
            light.direction = glm::vec3(transform() * glm::vec4(direction, 0.0f));
        }
        light.spotCutoffDegrees = cutoff;
        light.spotExponent = reader.nonNegative(7);
        light.color = reader.color(8);
        light.attenuation = attenuation;
        light.location = reader.at(-1);
        worldLights.push_back(light);
    }

    void readAttenuation(CommandReader& reader) {
        reader.expectArguments({"c0", "c1", "c2"});
        glm::vec3 value(reader.nonNegative(0), reader.nonNegative(1), reader.nonNegative(2));
        if (value == glm::vec3(0.0f)) {
            reader.failAt(0, "'attenuation' 0 0 0 divides by zero at every distance");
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
        addObject(reader, ShapeKind::teapot);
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
        // A zero-area triangle covers no pixel centre and no ray hits it, so its normal
        // is never used for shading; it only has to be a unit vector.
        face = glm::length(face) > 0.0f ? glm::normalize(face) : glm::vec3(0.0f, 0.0f, 1.0f);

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
                normal = glm::length(given) > 0.0f ? glm::normalize(given) : face;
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
        Expectation expectation;
        auto mode = parseShadingMode(reader.word(0));
        if (!mode) reader.failAt(0, "'expect' MODE must be flat, gouraud or phong, got " + reader.quotedWord(0));
        if (!isGateMetric(reader.word(1))) {
            reader.failAt(1, "'expect': unknown metric " + reader.quotedWord(1) +
                                 " (CLASS.METRIC, e.g. interior.max or missed_highlight.count)");
        }
        auto op = parseCompareOp(reader.word(2));
        if (!op) reader.failAt(2, "'expect' OP must be one of < <= > >= ==, got " + reader.quotedWord(2));
        expectation.mode = *mode;
        expectation.metric = std::string(reader.word(1));
        expectation.op = *op;
        expectation.value = reader.decimal(3);
        expectation.location = reader.at(-1);
        scene.expectations.push_back(std::move(expectation));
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
        DepthRange range = chooseDepthRange(camera.view, scene.objects);
        camera.zNear = options.zNear.value_or(range.zNear);
        camera.zFar = options.zFar.value_or(range.zFar);
        camera.projection = glm::perspective(glm::radians(camera.fovyDegrees), aspect, camera.zNear, camera.zFar);

        // Lights to eye space by the view matrix, as the lecture's display code does.
        glm::mat3 viewRotation(camera.view);
        for (Light light : worldLights) {
            if (light.type != LightType::directional) {
                light.position = glm::vec3(camera.view * glm::vec4(light.position, 1.0f));
            }
            if (light.type != LightType::point) light.direction = glm::normalize(viewRotation * light.direction);
            scene.lights.push_back(light);
        }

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

    std::string file;
    std::filesystem::path baseDirectory;
    const ParseOptions& options;
    DialectDecision dialect;
    Scene scene;

    int sizeLine = 0;
    int cameraLine = 0;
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
