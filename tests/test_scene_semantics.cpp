// Tests of what a parsed scene means: transforms, lights, materials, dialects, camera,
// effects and objects, pinned to the rules of SCENE_LANGUAGE.md that the course's
// images depend on. Expected values are worked out by hand (in the comments) or with
// GLM from the inputs, never read back from the parser's own helpers.
#include "scenes/parser.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace shadecheck::scenes {
namespace {

// Tolerance for values computed through a few float matrix products: ~100 ulp at 1.
constexpr float tolerance = 1e-5f;

// A camera with a rotated view (not looking down an axis), so eye space differs from
// world space in both rotation and translation.
const std::string obliqueCamera = "camera 1 2 8 0 0 0 0 1 0 45";
// A camera at (0,0,5) looking at the origin: its view is a pure translation by -5 in z.
const std::string axisCamera = "camera 0 0 5 0 0 0 0 1 0 45";

// "size 200 100", the camera, then the body from line 3 on.
std::string sceneText(const std::string& body, const std::string& camera = obliqueCamera) {
    return "size 200 100\n" + camera + "\n" + body;
}

Scene parse(const std::string& text, const ParseOptions& options = {}) {
    return parseSceneText(text, "test.scene", SHADECHECK_SOURCE_DIR "/tests", options);
}

Scene parseBody(const std::string& body, const std::string& camera = obliqueCamera) {
    return parse(sceneText(body, camera));
}

glm::mat4 obliqueView() { return glm::lookAt(glm::vec3(1, 2, 8), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0)); }

template <glm::length_t N>
std::string str(const glm::vec<N, float>& v) {
    std::ostringstream out;
    out.precision(9);
    out << "(";
    for (glm::length_t i = 0; i < N; ++i) out << (i ? ", " : "") << v[i];
    return out.str() + ")";
}

template <glm::length_t N>
::testing::AssertionResult near(const glm::vec<N, float>& actual, const glm::vec<N, float>& expected,
                                float within = tolerance) {
    for (glm::length_t i = 0; i < N; ++i) {
        if (!(std::abs(actual[i] - expected[i]) <= within)) {
            return ::testing::AssertionFailure() << "got " << str(actual) << ", expected " << str(expected)
                                                 << " (within " << within << ")";
        }
    }
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult near(const glm::mat4& actual, const glm::mat4& expected, float within = tolerance) {
    for (int column = 0; column < 4; ++column) {
        if (!near(actual[column], expected[column], within)) {
            return ::testing::AssertionFailure() << "column " << column << ": got " << str(actual[column])
                                                 << ", expected " << str(expected[column]);
        }
    }
    return ::testing::AssertionSuccess();
}

// Object space to world space, as an engine applies an object's model matrix.
glm::vec3 toWorld(const Object& object, glm::vec3 local) {
    return glm::vec3(object.model * glm::vec4(local, 1.0f));
}

glm::vec3 eyePoint(const glm::mat4& view, glm::vec3 world) { return glm::vec3(view * glm::vec4(world, 1.0f)); }
glm::vec3 eyeDirection(const glm::mat4& view, glm::vec3 world) {
    return glm::normalize(glm::mat3(view) * world);
}

// ---------------------------------------------------------------------------------
// Transforms: M = M * T, so the last command is applied to the object first.

TEST(Transforms, RightMultiplyTheCurrentMatrix) {
    Scene scene = parseBody("translate 1 0 0\nscale 2 2 2\nsphere 0 0 0 1\n");
    ASSERT_EQ(scene.objects.size(), 1u);
    // T * S * (1,0,0) = T * (2,0,0) = (3,0,0); left-multiplying would give S * T: (4,0,0).
    EXPECT_TRUE(near(toWorld(scene.objects[0], {1, 0, 0}), glm::vec3(3, 0, 0)));
    EXPECT_TRUE(near(toWorld(scene.objects[0], {0, 0, 0}), glm::vec3(1, 0, 0)));

    // The other order: S * T * (0,0,0) = S * (1,0,0) = (2,0,0), where T * S would give (1,0,0).
    Scene reversed = parseBody("scale 2 2 2\ntranslate 1 0 0\nsphere 0 0 0 1\n");
    ASSERT_EQ(reversed.objects.size(), 1u);
    EXPECT_TRUE(near(toWorld(reversed.objects[0], {0, 0, 0}), glm::vec3(2, 0, 0)));
    EXPECT_TRUE(near(toWorld(reversed.objects[0], {1, 0, 0}), glm::vec3(4, 0, 0)));
}

TEST(Transforms, RotateIsCounterClockwiseInDegrees) {
    Scene scene = parseBody(
        "pushTransform\nrotate 0 0 1 90\nsphere 0 0 0 1\npopTransform\n"
        "pushTransform\nrotate 0 0 5 90\nsphere 0 0 0 1\npopTransform\n"  // axis normalized, as glRotate
        "pushTransform\nrotate 1 0 0 90\nsphere 0 0 0 1\npopTransform\n");
    ASSERT_EQ(scene.objects.size(), 3u);
    EXPECT_TRUE(near(toWorld(scene.objects[0], {1, 0, 0}), glm::vec3(0, 1, 0)));
    EXPECT_TRUE(near(toWorld(scene.objects[1], {1, 0, 0}), glm::vec3(0, 1, 0)));
    // A quarter turn about +x takes +y to +z.
    EXPECT_TRUE(near(toWorld(scene.objects[2], {0, 1, 0}), glm::vec3(0, 0, 1)));
}

TEST(Transforms, TriTakesTheTransformAtTheTriLine) {
    // The vertices are read under a translation that is popped before the `tri`.
    Scene scene = parseBody(
        "pushTransform\ntranslate 9 9 9\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\npopTransform\n"
        "translate 5 0 0\ntri 0 1 2\n");
    ASSERT_EQ(scene.objects.size(), 1u);
    const Object& object = scene.objects[0];
    ASSERT_EQ(object.mesh.triangles.size(), 1u);
    const glm::uvec3 t = object.mesh.triangles[0];
    const glm::vec3 expected[3] = {{5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(near(toWorld(object, object.mesh.positions[t[i]]), expected[i])) << "corner " << i;
        // `tri` gets the face normal of its counter-clockwise corners: +z here.
        EXPECT_TRUE(near(object.mesh.normals[t[i]], glm::vec3(0, 0, 1))) << "corner " << i;
    }
}

TEST(Transforms, NormalsTransformByTheInverseTranspose) {
    Scene scene = parseBody(
        "vertexnormal 0 0 0 1 1 0\nvertexnormal 1 0 0 1 1 0\nvertexnormal 0 1 0 1 1 0\n"
        "scale 1 4 1\ntrinormal 0 1 2\n");
    ASSERT_EQ(scene.objects.size(), 1u);
    const Object& object = scene.objects[0];
    ASSERT_EQ(object.mesh.triangles.size(), 1u);
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(object.model)));
    // inverse(diag(1,4,1)) = diag(1,1/4,1): (1,1,0)/sqrt2 -> (1,0.25,0)/sqrt2, normalized
    // (1,0.25,0)/sqrt(1.0625). M itself would give (1,4,0)/sqrt17: a different direction.
    const glm::vec3 expectedWorld(1.0f / std::sqrt(1.0625f), 0.25f / std::sqrt(1.0625f), 0.0f);
    for (int i = 0; i < 3; ++i) {
        const glm::vec3 stored = object.mesh.normals[object.mesh.triangles[0][i]];
        EXPECT_NEAR(glm::length(stored), 1.0f, 1e-6f) << "stored normal " << str(stored) << " is not unit";
        EXPECT_TRUE(near(stored, glm::vec3(1, 1, 0) / std::sqrt(2.0f)));
        EXPECT_TRUE(near(glm::normalize(normalMatrix * stored), expectedWorld)) << "corner " << i;
    }
    // The vertexnormal positions are scaled like any others: (0,1,0) -> (0,4,0).
    EXPECT_TRUE(near(toWorld(object, object.mesh.positions[object.mesh.triangles[0][2]]), glm::vec3(0, 4, 0)));
}

TEST(Transforms, PopRestoresThePushedMatrix) {
    Scene scene = parseBody(
        "translate 1 0 0\n"
        "pushTransform\ntranslate 0 5 0\n"
        "pushTransform\nscale 2 2 2\nsphere 0 0 0 1\npopTransform\n"
        "sphere 0 0 0 1\n"
        "popTransform\n"
        "sphere 0 0 0 1\n");
    ASSERT_EQ(scene.objects.size(), 3u);
    const glm::mat4 identity(1.0f);
    EXPECT_TRUE(near(toWorld(scene.objects[0], {1, 0, 0}), glm::vec3(3, 5, 0)));
    EXPECT_TRUE(near(scene.objects[1].model, glm::translate(identity, glm::vec3(1, 5, 0))));
    EXPECT_TRUE(near(scene.objects[2].model, glm::translate(identity, glm::vec3(1, 0, 0))));
}

// ---------------------------------------------------------------------------------
// hw2 lights: `light x y z w r g b a`, fixed in world space.

TEST(Hw2Lights, IgnoreTheModellingStack) {
    const std::string lights = "light 1 2 3 1 1 1 1 1\nlight 0 1 1 0 1 1 1 1\nsphere 1\n";
    Scene moved = parseBody("translate 10 0 0\nrotate 0 1 0 90\nscale 3 3 3\n" + lights);
    Scene plain = parseBody(lights);
    const glm::mat4 view = obliqueView();
    for (const Scene* scene : {&moved, &plain}) {
        ASSERT_EQ(scene->dialect, Dialect::hw2);
        ASSERT_EQ(scene->lights.size(), 2u);
        EXPECT_EQ(scene->lights[0].type, LightType::point);
        EXPECT_TRUE(near(scene->lights[0].position, eyePoint(view, {1, 2, 3})));
        // w = 0: directional, towards (0,1,1) in world space, moved by the view's rotation.
        EXPECT_EQ(scene->lights[1].type, LightType::directional);
        EXPECT_TRUE(near(scene->lights[1].direction, eyeDirection(view, {0, 1, 1})));
    }
}

TEST(Hw2Lights, HomogeneousPositionIsDividedByW) {
    Scene scene = parseBody("light 2 4 6 2 0.5 0.25 0.125 0.9\nlight 2 4 6 -2 1 1 1 1\nsphere 1\n");
    ASSERT_EQ(scene.lights.size(), 2u);
    const glm::mat4 view = obliqueView();
    EXPECT_EQ(scene.lights[0].type, LightType::point);
    EXPECT_TRUE(near(scene.lights[0].position, eyePoint(view, {1, 2, 3})));
    EXPECT_TRUE(near(scene.lights[0].color, glm::vec3(0.5f, 0.25f, 0.125f)));  // alpha ignored
    EXPECT_EQ(scene.lights[0].attenuation, glm::vec3(1, 0, 0));
    EXPECT_TRUE(near(scene.lights[1].position, eyePoint(view, {-1, -2, -3})));
}

TEST(Hw2Lights, MoreThanTheCoursesTenAreAllowed) {
    std::string body;
    for (int i = 0; i < 12; ++i) body += "light " + std::to_string(i) + " 1 1 1 1 1 1 1\n";
    Scene scene = parseBody(body + "sphere 1\n");
    EXPECT_EQ(scene.lights.size(), 12u);
}

// What the lit terms can reach is taken channel by channel: a red light on a blue
// material reaches neither channel far (the precision budget scales with it).
TEST(LightingScale, IsTheLargestChannelsReach) {
    Scene scene = parseBody("point 0 0 3 1 0 0\npoint 0 3 0 0 0 0.25\ndiffuse 0.5 0 2\nspecular 0 0.1 0\nsphere 0 0 0 1\n");
    EXPECT_DOUBLE_EQ(scene.lightingScale(), 0.5);  // R: 0.5 x 1, G: 0.1 x 0, B: 2 x 0.25
    scene = parseBody("directional 0 0 1 0 0 1\ndiffuse 1 0 0\nsphere 0 0 0 1\n");
    EXPECT_DOUBLE_EQ(scene.lightingScale(), 0.0);
    scene = parseBody("attenuation 0.25 0 0\npoint 0 0 3 1 1 1\ndiffuse 0.5 0.5 0.5\nsphere 0 0 0 1\n");
    EXPECT_DOUBLE_EQ(scene.lightingScale(), 2.0);  // 1/c0 = 4: the attenuation's largest value
}

// ---------------------------------------------------------------------------------
// hw3 lights: take the transform current when declared.

TEST(Hw3Lights, PointTakesTheCurrentTransform) {
    Scene scene = parseBody(
        "translate 1 0 0\npoint 0 0 0 1 1 1\n"
        "pushTransform\nscale 2 2 2\npoint 1 0 0 1 1 1\npopTransform\n"
        "point 0 1 0 1 1 1\n");
    ASSERT_EQ(scene.lights.size(), 3u);
    const glm::mat4 view = obliqueView();
    EXPECT_TRUE(near(scene.lights[0].position, eyePoint(view, {1, 0, 0})));
    EXPECT_TRUE(near(scene.lights[1].position, eyePoint(view, {3, 0, 0})));  // T * S * (1,0,0)
    EXPECT_TRUE(near(scene.lights[2].position, eyePoint(view, {1, 1, 0})));
    for (const Light& light : scene.lights) EXPECT_EQ(light.type, LightType::point);
}

TEST(Hw3Lights, DirectionalTurnsWithRotate) {
    Scene scene = parseBody("rotate 0 0 1 90\ndirectional 1 0 0 1 1 1\n");
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].type, LightType::directional);
    // +x turned a quarter turn about z is +y in world space.
    EXPECT_TRUE(near(scene.lights[0].direction, eyeDirection(obliqueView(), {0, 1, 0})));
}

TEST(Hw3Lights, DirectionalPointsTowardsTheLightAsAUnitVector) {
    // The axis camera's view has no rotation: world directions are eye directions.
    Scene scene = parseBody("directional 0 0 3 1 1 1\ndirectional 0 2 0 1 1 1\n", axisCamera);
    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_TRUE(near(scene.lights[0].direction, glm::vec3(0, 0, 1)));  // towards the eye, not (0,0,-1)
    EXPECT_TRUE(near(scene.lights[1].direction, glm::vec3(0, 1, 0)));
}

TEST(Hw3Lights, AttenuationIsLatchedPerLight) {
    Scene scene = parseBody(
        "point 0 0 0 1 1 1\n"
        "attenuation 1 0 1\npoint 1 0 0 1 1 1\n"
        "attenuation 0 1 0\npoint 2 0 0 1 1 1\n");
    ASSERT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.lights[0].attenuation, glm::vec3(1, 0, 0));
    EXPECT_EQ(scene.lights[1].attenuation, glm::vec3(1, 0, 1));
    EXPECT_EQ(scene.lights[2].attenuation, glm::vec3(0, 1, 0));
    // Declaration order is kept.
    const glm::mat4 view = obliqueView();
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(near(scene.lights[i].position, eyePoint(view, {float(i), 0, 0}))) << "light " << i;
    }
}

TEST(Hw3Lights, SpotTakesTheCurrentTransform) {
    // Rx(90) takes (0,0,-1) to (0,1,0); then the translation moves the apex to (0,1,0).
    Scene scene = parseBody("attenuation 1 0.5 0\ntranslate 0 1 0\nrotate 1 0 0 90\nspot 0 0 0 0 0 -1 30 2 1 0.5 0.25\n");
    ASSERT_EQ(scene.lights.size(), 1u);
    const Light& spot = scene.lights[0];
    const glm::mat4 view = obliqueView();
    EXPECT_EQ(spot.type, LightType::spot);
    EXPECT_TRUE(near(spot.position, eyePoint(view, {0, 1, 0})));
    EXPECT_TRUE(near(spot.direction, eyeDirection(view, {0, 1, 0})));
    EXPECT_FLOAT_EQ(spot.spotCutoffDegrees, 30.0f);
    EXPECT_FLOAT_EQ(spot.spotExponent, 2.0f);
    EXPECT_TRUE(near(spot.color, glm::vec3(1, 0.5f, 0.25f)));
    EXPECT_EQ(spot.attenuation, glm::vec3(1, 0.5f, 0));
}

// ---------------------------------------------------------------------------------
// Materials

TEST(Materials, AmbientDefaultsByDialect) {
    Scene hw3 = parseBody("sphere 0 0 0 1\n");
    Scene hw2 = parseBody("sphere 1\n");
    ASSERT_EQ(hw3.dialect, Dialect::hw3);
    ASSERT_EQ(hw2.dialect, Dialect::hw2);
    EXPECT_EQ(hw3.objects.at(0).material.ambient, glm::vec3(0.2f));
    EXPECT_EQ(hw2.objects.at(0).material.ambient, glm::vec3(0.0f));
}

TEST(Materials, LatchedWhenEachObjectIsRead) {
    Scene scene = parseBody(
        "diffuse .1 .2 .3\nspecular 1 1 1\nshininess 20\nsphere 0 0 0 1\n"
        "diffuse .9 .8 .7\nemission .5 0 0\nambient 0 0 0\nsphere 2 0 0 1\n"
        "diffuse 0 0 0\n");  // after the last object: changes nothing read
    ASSERT_EQ(scene.objects.size(), 2u);
    const Material& first = scene.objects[0].material;
    const Material& second = scene.objects[1].material;
    EXPECT_TRUE(near(first.diffuse, glm::vec3(.1f, .2f, .3f)));
    EXPECT_TRUE(near(first.specular, glm::vec3(1)));
    EXPECT_FLOAT_EQ(first.shininess, 20.0f);
    EXPECT_TRUE(near(first.emission, glm::vec3(0)));
    EXPECT_TRUE(near(first.ambient, glm::vec3(0.2f)));
    EXPECT_TRUE(near(second.diffuse, glm::vec3(.9f, .8f, .7f)));
    EXPECT_TRUE(near(second.specular, glm::vec3(1)));  // unchanged values carry over
    EXPECT_FLOAT_EQ(second.shininess, 20.0f);
    EXPECT_TRUE(near(second.emission, glm::vec3(.5f, 0, 0)));
    EXPECT_TRUE(near(second.ambient, glm::vec3(0)));
}

TEST(Materials, Hw2ColorsDropTheAlpha) {
    Scene scene = parseBody("diffuse .1 .2 .3 .4\nsphere 1\ndiffuse .9 .8 .7 1\nsphere 1\n");
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_TRUE(near(scene.objects[0].material.diffuse, glm::vec3(.1f, .2f, .3f)));
    EXPECT_TRUE(near(scene.objects[1].material.diffuse, glm::vec3(.9f, .8f, .7f)));
}

// ---------------------------------------------------------------------------------
// Dialects

TEST(Dialect, SphereSizeWithSharedCommandsIsHw2) {
    Scene scene = parseBody("shininess 3\noutput a.png\ntranslate 1 0 0\nsphere 1\n");
    EXPECT_EQ(scene.dialect, Dialect::hw2);
    EXPECT_EQ(scene.dialectSource, DialectSource::detected);
    EXPECT_NE(scene.dialectReason.find("line 6"), std::string::npos) << scene.dialectReason;
    EXPECT_EQ(scene.objects.at(0).material.ambient, glm::vec3(0));
}

TEST(Dialect, Hw3CommandsAreDetected) {
    Scene scene = parseBody("shininess 3\npoint 0 0 0 1 1 1\n");
    EXPECT_EQ(scene.dialect, Dialect::hw3);
    EXPECT_EQ(scene.dialectSource, DialectSource::detected);
}

TEST(Dialect, NoDialectCommandDefaultsToHw3) {
    Scene scene = parseBody("shininess 3\n");
    EXPECT_EQ(scene.dialect, Dialect::hw3);
    EXPECT_EQ(scene.dialectSource, DialectSource::defaulted);
}

TEST(Dialect, CommandLineWinsOverTheDefault) {
    ParseOptions options;
    options.dialect = Dialect::hw2;
    Scene scene = parse(sceneText("shininess 3\nsphere 1\n"), options);
    EXPECT_EQ(scene.dialect, Dialect::hw2);
    EXPECT_EQ(scene.dialectSource, DialectSource::commandLine);
    EXPECT_FALSE(scene.effects.shadows);
    Scene plain = parse(sceneText("shininess 3\n"), options);
    EXPECT_EQ(plain.dialect, Dialect::hw2);  // would default to hw3 without the option
}

TEST(Dialect, CommandLineWinsOverDetection) {
    // Detection says hw2 ('sphere size'); forced hw3, the same line is a conflict.
    const std::string text = sceneText("sphere 1\n");
    EXPECT_EQ(parse(text).dialect, Dialect::hw2);
    ParseOptions options;
    options.dialect = Dialect::hw3;
    try {
        parse(text, options);
        ADD_FAILURE() << "a hw2 'sphere 1' parsed under --dialect hw3";
    } catch (const SceneError& error) {
        EXPECT_EQ(error.location.line, 3) << error.what();
    }
}

TEST(Dialect, CommandLineWinsOverTheDialectLine) {
    ParseOptions options;
    options.dialect = Dialect::hw2;
    Scene scene = parse("dialect hw3\n" + sceneText("sphere 1\n"), options);
    EXPECT_EQ(scene.dialect, Dialect::hw2);
    EXPECT_EQ(scene.dialectSource, DialectSource::commandLine);
}

TEST(Dialect, DialectLineAtTheTopIsHonored) {
    Scene scene = parse("# comments and blank lines may come first\n\ndialect hw2\n" + sceneText("shininess 3\n"));
    EXPECT_EQ(scene.dialect, Dialect::hw2);
    EXPECT_EQ(scene.dialectSource, DialectSource::sceneCommand);
    EXPECT_FALSE(scene.effects.shadows);
    Scene hw3 = parse("dialect hw3\n" + sceneText("shininess 3\n"));
    EXPECT_EQ(hw3.dialect, Dialect::hw3);
    EXPECT_EQ(hw3.dialectSource, DialectSource::sceneCommand);
}

// ---------------------------------------------------------------------------------
// Camera: gluLookAt + gluPerspective.

TEST(Camera, ViewIsLookAtAndProjectionIsPerspective) {
    Scene scene = parse("size 640 480\ncamera 1 2 8 0 0.5 0 0 1 0 40\nsphere 0 0 0 1\n");
    const Camera& camera = scene.camera;
    EXPECT_EQ(camera.eye, glm::vec3(1, 2, 8));
    EXPECT_EQ(camera.center, glm::vec3(0, 0.5f, 0));
    EXPECT_EQ(camera.up, glm::vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(camera.fovyDegrees, 40.0f);
    EXPECT_TRUE(near(camera.view, glm::lookAt(glm::vec3(1, 2, 8), glm::vec3(0, 0.5f, 0), glm::vec3(0, 1, 0))));
    ASSERT_GT(camera.zNear, 0.0f);
    ASSERT_LT(camera.zNear, camera.zFar);
    EXPECT_TRUE(near(camera.projection,
                     glm::perspective(glm::radians(40.0f), 640.0f / 480.0f, camera.zNear, camera.zFar)));
}

TEST(Camera, UpNeedNotBeOrthogonal) {
    Scene scene = parse("size 640 480\ncamera 0 -2 2 0 0 0 0 1 1 30\nsphere 0 0 0 0.5\n");
    const glm::mat4& view = scene.camera.view;
    EXPECT_TRUE(near(view, glm::lookAt(glm::vec3(0, -2, 2), glm::vec3(0), glm::vec3(0, 1, 1))));
    // The eye goes to the origin and the centre onto -z at distance |(0,-2,2)| = 2 sqrt2.
    EXPECT_TRUE(near(eyePoint(view, {0, -2, 2}), glm::vec3(0)));
    EXPECT_TRUE(near(eyePoint(view, {0, 0, 0}), glm::vec3(0, 0, -2.0f * std::sqrt(2.0f))));
}

TEST(Camera, DepthRangeEnclosesEverythingInFront) {
    // Eye at z = 10 looking down -z: depth = 10 - z. A sphere at the origin (true surface
    // at depths 9..11), one at z = -30 of radius 2 (38..42) and a triangle from depth 1
    // to depth -2 (behind the eye).
    Scene scene = parse(
        "size 200 100\ncamera 0 0 10 0 0 0 0 1 0 45\n"
        "sphere 0 0 0 1\nsphere 0 0 -30 2\n"
        "vertex 0 0 9\nvertex 1 0 9\nvertex 0 1 12\ntri 0 1 2\n");
    const Camera& camera = scene.camera;
    ASSERT_GT(camera.zNear, 0.0f);
    ASSERT_LT(camera.zNear, camera.zFar);
    int inFront = 0;
    for (const Object& object : scene.objects) {
        for (glm::vec3 p : object.mesh.positions) {
            float depth = -eyePoint(camera.view, toWorld(object, p)).z;
            if (depth <= 0.0f) continue;
            ++inFront;
            EXPECT_GE(depth, camera.zNear) << object << " vertex " << str(p);
            EXPECT_LE(depth, camera.zFar) << object << " vertex " << str(p);
        }
    }
    EXPECT_GT(inFront, 100);
    // The analytic spheres' true surfaces reach depth 42 and the triangle depth 1.
    EXPECT_LE(camera.zNear, 1.0f);
    EXPECT_GE(camera.zFar, 42.0f);
    EXPECT_TRUE(near(camera.projection, glm::perspective(glm::radians(45.0f), 2.0f, camera.zNear, camera.zFar)));
}

TEST(Camera, AnalyticSurfacesLieInsideTheDepthRange) {
    // At level 1 the unit sphere's mesh is an octahedron with corners on the axes. Seen
    // along (1,1,1) from distance D = 4 sqrt3, the corners reach only D -+ 1/sqrt3 in
    // depth, but the true surface, which the tracer's exact mode hits, spans D -+ 1.
    Scene scene = parse("size 200 100\ncamera 4 4 4 0 0 0 0 1 0 45\ntessellation 1\nsphere 0 0 0 1\n");
    const float distance = 4.0f * std::sqrt(3.0f);
    EXPECT_LE(scene.camera.zNear, distance - 1.0f);
    EXPECT_GE(scene.camera.zFar, distance + 1.0f);
}

TEST(Camera, OptionsOverrideDepthRangeAndSize) {
    ParseOptions options;
    options.zNear = 0.5f;
    options.zFar = 50.0f;
    options.width = 300;
    options.height = 100;
    Scene scene = parse(sceneText("sphere 0 0 0 1\n"), options);
    EXPECT_EQ(scene.width, 300);
    EXPECT_EQ(scene.height, 100);
    EXPECT_FLOAT_EQ(scene.camera.zNear, 0.5f);
    EXPECT_FLOAT_EQ(scene.camera.zFar, 50.0f);
    EXPECT_TRUE(near(scene.camera.projection, glm::perspective(glm::radians(45.0f), 3.0f, 0.5f, 50.0f)));
}

// ---------------------------------------------------------------------------------
// Effects: on only where the scene calls for them.

TEST(Effects, ShadowsByDialectUnlessOverridden) {
    EXPECT_TRUE(parseBody("sphere 0 0 0 1\n").effects.shadows);
    EXPECT_FALSE(parseBody("sphere 1\n").effects.shadows);
    EXPECT_FALSE(parseBody("shadows off\nsphere 0 0 0 1\n").effects.shadows);
    EXPECT_TRUE(parseBody("shadows on\nsphere 1\n").effects.shadows);
    EXPECT_TRUE(parseBody("shadows off\nshadows on\nsphere 0 0 0 1\n").effects.shadows);  // the last one wins
}

TEST(Effects, ReflectionNeedsHw3DepthAndSpecular) {
    const std::string shiny = "specular .5 .5 .5\nsphere 0 0 0 1\n";
    EXPECT_TRUE(parseBody(shiny).effects.reflection);  // maxdepth defaults to 5
    EXPECT_EQ(parseBody(shiny).maxDepth, 5);
    EXPECT_TRUE(parseBody("maxdepth 2\n" + shiny).effects.reflection);
    EXPECT_FALSE(parseBody("maxdepth 1\n" + shiny).effects.reflection);
    EXPECT_FALSE(parseBody("sphere 0 0 0 1\n").effects.reflection);                     // no specular
    EXPECT_FALSE(parseBody("specular 0 0 0\nsphere 0 0 0 1\n").effects.reflection);     // all zero
    EXPECT_FALSE(parseBody("sphere 0 0 0 1\nspecular 1 1 1\n").effects.reflection);     // after the object
    EXPECT_TRUE(parseBody("sphere 0 0 0 1\nspecular 0 0 .1\nsphere 3 0 0 1\n").effects.reflection);
    EXPECT_FALSE(parseBody("specular .5 .5 .5 1\nsphere 1\n").effects.reflection);      // hw2
}

TEST(Effects, AttenuationOnlyForAnAttenuatedPointLight) {
    EXPECT_FALSE(parseBody("point 0 0 0 1 1 1\n").effects.attenuation);
    EXPECT_FALSE(parseBody("attenuation 1 0 0\npoint 0 0 0 1 1 1\n").effects.attenuation);
    EXPECT_TRUE(parseBody("attenuation 1 0 1\npoint 0 0 0 1 1 1\n").effects.attenuation);
    EXPECT_TRUE(parseBody("point 0 0 0 1 1 1\nattenuation 0 1 0\npoint 1 0 0 1 1 1\n").effects.attenuation);
    EXPECT_FALSE(parseBody("point 0 0 0 1 1 1\nattenuation 1 0 1\n").effects.attenuation);  // after the last light
    EXPECT_FALSE(parseBody("attenuation 0 0 1\ndirectional 0 0 1 1 1 1\n").effects.attenuation);
    EXPECT_FALSE(parseBody("light 0 0 0 1 1 1 1 1\nsphere 1\n").effects.attenuation);  // hw2 has none
}

TEST(Effects, SpotLightsWhenASpotExists) {
    EXPECT_TRUE(parseBody("spot 0 0 0 0 0 -1 30 1 1 1 1\n").effects.spotLights);
    EXPECT_FALSE(parseBody("point 0 0 0 1 1 1\ndirectional 0 0 1 1 1 1\n").effects.spotLights);
}

// ---------------------------------------------------------------------------------
// Number syntax and layout

TEST(Numbers, SignsLeadingPointsAndExponents) {
    Scene scene = parseBody("vertex +1 -1 .5\nvertex 1e-3 -0 2.\nvertex -.25 +0.5 1E1\ntri 0 1 2\n");
    ASSERT_EQ(scene.objects.size(), 1u);
    const Mesh& mesh = scene.objects[0].mesh;
    ASSERT_EQ(mesh.triangles.size(), 1u);
    const glm::vec3 a = mesh.positions[mesh.triangles[0][0]];
    const glm::vec3 b = mesh.positions[mesh.triangles[0][1]];
    const glm::vec3 c = mesh.positions[mesh.triangles[0][2]];
    EXPECT_EQ(a, glm::vec3(1.0f, -1.0f, 0.5f));
    EXPECT_FLOAT_EQ(b.x, 1e-3f);
    EXPECT_EQ(b.y, 0.0f);
    EXPECT_EQ(b.z, 2.0f);
    EXPECT_EQ(c, glm::vec3(-0.25f, 0.5f, 10.0f));
}

TEST(Numbers, TabsCrlfCommentsAndIndentation) {
    const std::string text =
        "# a scene saved by a Windows editor\r\n"
        "size\t200 100\r\n"
        "\tcamera 0 0 5  0 0 0\t0 1 0   45   # looking down -z\r\n"
        "\r\n"
        "   diffuse 0.5\t0.25 0.125\r\n"
        "\t\tsphere 1 2 3 0.5 # trailing comment\r\n"
        "    # an indented comment\r\n";
    Scene scene = parse(text);
    EXPECT_EQ(scene.width, 200);
    EXPECT_EQ(scene.height, 100);
    EXPECT_EQ(scene.camera.eye, glm::vec3(0, 0, 5));
    EXPECT_FLOAT_EQ(scene.camera.fovyDegrees, 45.0f);
    ASSERT_EQ(scene.objects.size(), 1u);
    ASSERT_TRUE(scene.objects[0].sphere.has_value());
    EXPECT_EQ(scene.objects[0].sphere->center, glm::vec3(1, 2, 3));
    EXPECT_FLOAT_EQ(scene.objects[0].sphere->radius, 0.5f);
    EXPECT_EQ(scene.objects[0].material.diffuse, glm::vec3(0.5f, 0.25f, 0.125f));
    EXPECT_EQ(scene.objects[0].location.line, 6);
}

// ---------------------------------------------------------------------------------
// Objects

TEST(Objects, IdsInDeclarationOrderAndTriRunsGrouped) {
    const std::string body =
        "sphere 0 0 0 1\n"                                  // 3: object 0
        "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"        // 4-6
        "tri 0 1 2\ntri 0 2 1\n"                            // 7-8: object 1, two triangles
        "diffuse 1 0 0\ntri 0 1 2\n"                        // 9-10: new material, object 2
        "translate 1 0 0\ntri 0 1 2\n"                      // 11-12: new transform, object 3
        "sphere 0 0 0 1\n"                                  // 13: object 4
        "tri 0 1 2\n";                                      // 14: after a sphere, object 5
    const struct {
        ShapeKind kind;
        int line;
        std::size_t triangles;
    } expected[] = {{ShapeKind::sphere, 3, 0},     {ShapeKind::triangles, 7, 2}, {ShapeKind::triangles, 10, 1},
                    {ShapeKind::triangles, 12, 1}, {ShapeKind::sphere, 13, 0},   {ShapeKind::triangles, 14, 1}};
    for (int run = 0; run < 2; ++run) {  // and the same on a second parse
        Scene scene = parseBody(body);
        ASSERT_EQ(scene.objects.size(), std::size(expected));
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const Object& object = scene.objects[i];
            EXPECT_EQ(object.id, static_cast<int>(i));
            EXPECT_EQ(object.kind, expected[i].kind) << object;
            EXPECT_EQ(object.location.line, expected[i].line) << object;
            if (expected[i].kind == ShapeKind::triangles) {
                EXPECT_EQ(object.mesh.triangleCount(), expected[i].triangles) << object;
            }
        }
        EXPECT_TRUE(near(scene.objects[2].material.diffuse, glm::vec3(1, 0, 0)));
        EXPECT_TRUE(near(toWorld(scene.objects[3], {0, 0, 0}), glm::vec3(1, 0, 0)));
    }
}

TEST(Objects, Hw2SphereAndCubeSizes) {
    Scene scene = parseBody("sphere 2\ncube 2\n");
    ASSERT_EQ(scene.objects.size(), 2u);
    const Object& sphere = scene.objects[0];
    ASSERT_TRUE(sphere.sphere.has_value());
    EXPECT_EQ(sphere.sphere->center, glm::vec3(0));
    EXPECT_FLOAT_EQ(sphere.sphere->radius, 2.0f);
    for (glm::vec3 p : sphere.mesh.positions) EXPECT_NEAR(glm::length(p), 2.0f, 1e-5f);
    const Object& cube = scene.objects[1];
    EXPECT_EQ(cube.kind, ShapeKind::cube);
    EXPECT_EQ(cube.mesh.triangleCount(), 12u);
    // Edge 2 centred at the origin: every corner coordinate is +-1.
    for (glm::vec3 p : cube.mesh.positions) EXPECT_TRUE(near(glm::abs(p), glm::vec3(1))) << str(p);
}

TEST(Objects, Hw3SphereCentreAndRadius) {
    Scene scene = parseBody("sphere 1 2 3 0.5\n");
    ASSERT_EQ(scene.objects.size(), 1u);
    const Object& sphere = scene.objects[0];
    ASSERT_TRUE(sphere.sphere.has_value());
    EXPECT_EQ(sphere.sphere->center, glm::vec3(1, 2, 3));
    EXPECT_FLOAT_EQ(sphere.sphere->radius, 0.5f);
    ASSERT_FALSE(sphere.mesh.positions.empty());
    for (glm::vec3 p : sphere.mesh.positions) EXPECT_NEAR(glm::length(p - glm::vec3(1, 2, 3)), 0.5f, 1e-5f);
}

TEST(Objects, ObjPathIsRelativeToTheBaseDirectory) {
    const std::filesystem::path directory =
        std::filesystem::temp_directory_path() / "shadecheck-test-scene-semantics";
    std::filesystem::create_directories(directory / "meshes");
    {
        std::ofstream obj(directory / "meshes" / "tri.obj");
        obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    }
    Scene scene = parseSceneText(sceneText("translate 0 0 -1\ndiffuse .5 .5 .5\nobj meshes/tri.obj\n"),
                                 "test.scene", directory);
    std::filesystem::remove_all(directory);
    ASSERT_EQ(scene.objects.size(), 1u);
    const Object& object = scene.objects[0];
    EXPECT_EQ(object.kind, ShapeKind::obj);
    EXPECT_EQ(object.mesh.triangleCount(), 1u);
    EXPECT_TRUE(near(toWorld(object, {0, 0, 0}), glm::vec3(0, 0, -1)));
    EXPECT_TRUE(near(object.material.diffuse, glm::vec3(.5f)));
}

// ---------------------------------------------------------------------------------
// Tessellation and shadecheck's own commands

TEST(Tessellation, LevelFromTheSceneAndTheCommandLine) {
    // 8 n (2n - 1) triangles: 8*3*5 = 120 at n = 3, 8*2*3 = 48 at n = 2.
    Scene scene = parseBody("tessellation 3\nsphere 1\n");
    EXPECT_EQ(scene.tessellationLevel, 3);
    EXPECT_EQ(scene.triangleCount(), 120u);
    EXPECT_EQ(parseBody("tessellation 3\nsphere 0 0 0 1\n").triangleCount(), 120u);
    // The level applies to every sphere, also those read before the `tessellation` line.
    EXPECT_EQ(parseBody("sphere 1\ntessellation 3\nsphere 1\n").triangleCount(), 240u);
    ParseOptions options;
    options.tessellationLevel = 2;
    Scene overridden = parse(sceneText("tessellation 3\nsphere 1\n"), options);
    EXPECT_EQ(overridden.tessellationLevel, 2);
    EXPECT_EQ(overridden.triangleCount(), 48u);
}

TEST(Tessellation, DefaultGivesAUnitSphereAboutTwoThousandTriangles) {
    Scene scene = parseBody("sphere 1\n");
    EXPECT_GE(scene.triangleCount(), 1500u);
    EXPECT_LE(scene.triangleCount(), 2500u);
}

TEST(Expect, StoredWithModeAndTheGateAsWritten) {
    Scene scene = parseBody("expect gouraud missed_highlight.count >= 1\nexpect phong  interior.max\t<=  1e-4\n");
    ASSERT_EQ(scene.expectations.size(), 2u);
    const Expectation& first = scene.expectations[0];
    EXPECT_EQ(first.mode, ShadingMode::gouraud);
    EXPECT_EQ(first.gateText(), "missed_highlight.count >= 1");
    EXPECT_EQ(first.location.line, 3);
    const Expectation& second = scene.expectations[1];
    EXPECT_EQ(second.mode, ShadingMode::phong);
    // Each word where it stands, whatever the spacing: errors point at it.
    EXPECT_EQ(second.metric.text, "interior.max");
    EXPECT_EQ(second.metric.location.column, 15);
    EXPECT_EQ(second.op.location.column, 28);
    EXPECT_EQ(second.bound.text, "1e-4");
    EXPECT_EQ(second.bound.location.column, 32);
    EXPECT_EQ(second.location.line, 4);
}

TEST(SceneCommands, OutputShadingAndMaxdepthAreStored) {
    Scene scene = parseBody("output result.png\nshading gouraud\nmaxdepth 3\nmaxverts 10\nmaxvertnorms 10\n");
    EXPECT_EQ(scene.outputName, "result.png");
    EXPECT_EQ(scene.shading, ShadingMode::gouraud);
    EXPECT_EQ(scene.maxDepth, 3);
    EXPECT_EQ(parseBody("shininess 1\n").shading, ShadingMode::phong);  // the default
}

}  // namespace
}  // namespace shadecheck::scenes
