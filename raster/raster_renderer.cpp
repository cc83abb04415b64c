#include "raster/raster_renderer.h"

#include <chrono>
#include <cstdlib>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <future>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/aov.h"
#include "image/sha256.h"
#include "raster/aov_targets.h"
#include "raster/gl.h"
#include "raster/gl_check.h"
#include "raster/gl_context.h"
#include "raster/mutation.h"
#include "raster/program.h"
#include "raster/program_cache.h"
#include "raster/render_targets.h"
#include "raster/scene_buffers.h"
#include "raster/shader_source.h"
#include "raster/uniform_layout.h"
#include "raster/user_pass.h"
#include "raster/user_program.h"

namespace shadecheck::raster {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The effects this engine simulated for the scene (SCENE_LANGUAGE.md, "Effects"): of
// the four, the rasterizer does attenuation and spot lights, never shadows or mirror
// reflection. Written with scenes' words ("attenuation,spot", "none"), as the tracer.
std::string simulatedEffects(const scenes::Scene& scene) {
    scenes::Effects possible;
    possible.attenuation = true;
    possible.spotLights = true;
    return scenes::toString(scene.effects.restrictedTo(possible));
}

// The light-not-in-eye-space mutant: the lights back where the scene file put them,
// world space, by the inverse of the (rigid) view matrix; w = 1 for positions, 0 for
// directions, which stay unit.
void undoViewTransform(LightUniforms& lights, const glm::mat4& view) {
    const glm::mat4 toWorld = glm::inverse(view);
    auto point = [&toWorld](glm::vec3 p) { return glm::vec3(toWorld * glm::vec4(p, 1.0f)); };
    auto direction = [&toWorld](glm::vec3 d) { return glm::vec3(toWorld * glm::vec4(d, 0.0f)); };
    for (DirectionalLightUniforms& light : lights.directional) light.direction = direction(light.direction);
    for (PointLightUniforms& light : lights.point) light.position = point(light.position);
    for (SpotLightUniforms& light : lights.spot) {
        light.position = point(light.position);
        light.direction = direction(light.direction);
    }
}

template <typename T>
void uploadUniforms(const GlObject& buffer, const std::vector<T>& data) {
    glBindBuffer(GL_UNIFORM_BUFFER, buffer.get());
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(), GL_DYNAMIC_DRAW);
}

}  // namespace

// Everything GL the renderer keeps between frames. Made on the first render, after the
// context exists (GL names are only valid in a current context).
struct RasterRenderer::Context {
    Context()
        : targets(static_cast<int>(aovTargets.size())),
          cameraBuffer(GlObject::create(GlKind::buffer)),
          objectBuffer(GlObject::create(GlKind::buffer)),
          directionalBuffer(GlObject::create(GlKind::buffer)),
          pointBuffer(GlObject::create(GlKind::buffer)),
          spotBuffer(GlObject::create(GlKind::buffer)) {
        GLint alignment = 0;
        glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
        checkGl("glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT)");
        // Each object's block starts at a multiple of the alignment GL demands of
        // glBindBufferRange offsets.
        const std::size_t a = alignment > 0 ? static_cast<std::size_t>(alignment) : 1;
        objectStride = (sizeof(ObjectUniforms) + a - 1) / a * a;
    }

    // The cached program for key, building (and checking) it on first use; with the
    // mutation's edits when there is one (the cache is emptied when it changes).
    GLuint program(const ProgramKey& key, const Mutation* mutation) {
        auto found = programs.find(key);
        if (found != programs.end()) return found->second.get();
        GlObject built = buildProgram(describe(key), surfaceSources(key, mutation), &programCache);
        bindUniformBlocks(built.get(), key);
        checkOutputLocations(built.get());
        return programs.emplace(key, std::move(built)).first->second.get();
    }

    void uploadUniformBuffers(const scenes::Scene& scene, const Mutation* mutation) {
        const CameraUniforms camera{scene.camera.projection};
        glBindBuffer(GL_UNIFORM_BUFFER, cameraBuffer.get());
        glBufferData(GL_UNIFORM_BUFFER, sizeof camera, &camera, GL_DYNAMIC_DRAW);

        objectStaging.assign(objectStride * scene.objects.size(), std::byte{0});
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const ObjectUniforms object = objectUniforms(scene.camera, scene.objects[i]);
            std::memcpy(objectStaging.data() + i * objectStride, &object, sizeof object);
        }
        glBindBuffer(GL_UNIFORM_BUFFER, objectBuffer.get());
        glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(objectStaging.size()), objectStaging.data(),
                     GL_DYNAMIC_DRAW);

        LightUniforms lights = lightUniforms(scene);
        if (mutation && mutation->lightsInWorldSpace) undoViewTransform(lights, scene.camera.view);
        uploadUniforms(directionalBuffer, lights.directional);
        uploadUniforms(pointBuffer, lights.point);
        uploadUniforms(spotBuffer, lights.spot);
        glBindBufferBase(GL_UNIFORM_BUFFER, cameraBinding, cameraBuffer.get());
        if (!lights.directional.empty()) glBindBufferBase(GL_UNIFORM_BUFFER, directionalLightBinding, directionalBuffer.get());
        if (!lights.point.empty()) glBindBufferBase(GL_UNIFORM_BUFFER, pointLightBinding, pointBuffer.get());
        if (!lights.spot.empty()) glBindBufferBase(GL_UNIFORM_BUFFER, spotLightBinding, spotBuffer.get());
        checkGl("uploading the uniform buffers");
    }

    // perObject(i) sets object i's uniforms before its draw.
    template <typename PerObject>
    void drawObjects(GLuint programName, const Mutation* mutation, PerObject perObject) {
        targets.bindAndClear(aovBackground());
        glUseProgram(programName);
        // An ordinary opaque GL frame: depth test, no blending, no culling (the lecture
        // draws both faces; closed meshes hide their back faces by depth).
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        // GL's default, stated: flat varyings come from the triangle's last vertex.
        const bool firstVertex = mutation && mutation->firstProvokingVertex;
        glProvokingVertex(firstVertex ? GL_FIRST_VERTEX_CONVENTION : GL_LAST_VERTEX_CONVENTION);
        buffers.bind();
        const std::vector<DrawRange>& ranges = buffers.ranges();
        for (std::size_t i = 0; i < ranges.size(); ++i) {
            if (ranges[i].indexCount == 0) continue;
            perObject(i);
            glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(ranges[i].indexCount), GL_UNSIGNED_INT,
                                     reinterpret_cast<const void*>(ranges[i].firstIndex * sizeof(std::uint32_t)),
                                     ranges[i].baseVertex);
        }
        checkGl("drawing the scene");
        glFinish();
        checkGl("glFinish");
        glBindVertexArray(0);
        glUseProgram(0);
    }

    void bindObjectBlock(std::size_t i) {
        glBindBufferRange(GL_UNIFORM_BUFFER, objectBinding, objectBuffer.get(), static_cast<GLintptr>(i * objectStride),
                          sizeof(ObjectUniforms));
    }

    // The user's programs (theirs, and the diagnosis's mutants), built once per pair of texts.
    GLuint userProgram(const UserProgram& user) {
        std::string texts = user.vertex.text + '\0' + user.fragment.text;
        auto found = userPrograms.find(texts);
        if (found == userPrograms.end()) {
            found = userPrograms.emplace(std::move(texts), raster::buildUserProgram(user)).first;
        }
        return found->second.get();
    }

    RenderTargets targets;
    SceneBuffers buffers;
    std::map<std::string, GlObject> userPrograms;
    ReadbackBuffer depthStaging;
    std::map<ProgramKey, GlObject> programs;
    ProgramCache programCache{ProgramCache::directoryFromEnvironment()};
    GlObject cameraBuffer;
    GlObject objectBuffer;
    GlObject directionalBuffer;
    GlObject pointBuffer;
    GlObject spotBuffer;
    std::size_t objectStride = sizeof(ObjectUniforms);
    std::vector<std::byte> objectStaging;
    ReadbackBuffer readbackStaging;
};

RasterRenderer::RasterRenderer() = default;
RasterRenderer::~RasterRenderer() = default;

std::size_t RasterRenderer::targetBytesPerPixel() {
    constexpr std::size_t rgba = 4 * sizeof(float);
    return aovTargets.size() * rgba + sizeof(float) + rgba;  // attachments, depth, readback staging
}

std::size_t RasterRenderer::meshBytes(const scenes::Scene& scene) { return SceneBuffers::bytesFor(scene); }

std::size_t RasterRenderer::programCount() const {
    return context ? context->programs.size() : 0;
}

std::size_t RasterRenderer::programsFromCache() const {
    return context ? context->programCache.loads() : 0;
}

void RasterRenderer::setMutation(const Mutation* mutation) {
    if (mutation) checkEdits(*mutation);
    activeMutation = mutation;
    if (context) context->programs.clear();
}

image::Provenance RasterRenderer::provenance() {
    const GlContextInfo& info = ensureGlContext();
    image::Provenance record;
    record.set("gl.vendor", info.vendor);
    record.set("gl.renderer", info.renderer);
    record.set("gl.version", info.version);
    record.set("gl.glsl_version", info.glslVersion);
    const char* threads = std::getenv("LP_NUM_THREADS");
    record.set("raster.threads", threads ? threads : "auto");
    return record;
}

std::string RasterRenderer::shaderSha256(const scenes::Scene& scene, scenes::ShadingMode mode) const {
    const StageSources sources = surfaceSources(programKeyFor(scene, programKindFor(mode)), activeMutation);
    image::Sha256 hash;
    hash.update(sources.vertex.text());
    hash.update(sources.fragment.text());
    return image::toHex(hash.digest());
}

image::Frame RasterRenderer::render(const scenes::Scene& scene, scenes::ShadingMode mode, RasterTimings* timings) {
    // The frame is made on a second thread while this one sets up and draws, which need
    // it only for the readback: its memory is touched for the first time there, and
    // fresh memory is slow on these machines (PLATFORM_FACTS; 27 MB at 640x480).
    std::future<image::Frame> made =
        std::async(std::launch::async, image::aov::makeRenderFrame, scene.width, scene.height);
    RasterTimings local;
    RasterTimings& t = timings ? *timings : local;
    draw(scene, programKeyFor(scene, programKindFor(mode)), t);
    image::Frame frame = made.get();
    readBack(frame, t);
    label(frame, scene, scenes::toString(mode), simulatedEffects(scene));
    return frame;
}

void RasterRenderer::renderInto(const scenes::Scene& scene, scenes::ShadingMode mode, image::Frame& frame,
                                RasterTimings* timings) {
    checkSize(frame, scene);
    RasterTimings local;
    RasterTimings& t = timings ? *timings : local;
    draw(scene, programKeyFor(scene, programKindFor(mode)), t);
    readBack(frame, t);
    label(frame, scene, scenes::toString(mode), simulatedEffects(scene));
}

void RasterRenderer::label(image::Frame& frame, const scenes::Scene& scene, std::string_view shading,
                           const std::string& effects) {
    frame.metadata()[std::string(image::aov::engineKey)] = "raster";
    frame.metadata()[std::string(image::aov::shadingKey)] = std::string(shading);
    frame.metadata()[std::string(image::aov::effectsKey)] = effects;
    frame.metadata()[std::string(image::aov::sceneKey)] = scene.sourceName;
}

void RasterRenderer::renderBaseline(const scenes::Scene& scene, image::Frame& frame, RasterTimings* timings,
                                    ProgramKind kind) {
    if (!isBaseline(kind)) throw std::invalid_argument("renderBaseline: not a baseline program kind");
    checkSize(frame, scene);
    RasterTimings local;
    RasterTimings& t = timings ? *timings : local;
    draw(scene, programKeyFor(scene, kind), t);
    readBack(frame, t);
    label(frame, scene, toString(kind), scenes::toString(scenes::Effects{}));
}

void RasterRenderer::checkSize(const image::Frame& frame, const scenes::Scene& scene) {
    if (frame.width() != scene.width || frame.height() != scene.height) {
        throw std::invalid_argument("the frame is " + std::to_string(frame.width()) + "x" +
                                    std::to_string(frame.height()) + " but the scene is " +
                                    std::to_string(scene.width) + "x" + std::to_string(scene.height));
    }
}

void RasterRenderer::draw(const scenes::Scene& scene, const ProgramKey& key, RasterTimings& t) {
    Clock::time_point start = Clock::now();
    ensureGlContext();
    if (!context) context = std::make_unique<Context>();
    // The baselines carry no shading: a mutation changes neither their program nor
    // anything they upload or draw.
    const bool surface = !isBaseline(key.kind);
    const Mutation* planted = surface ? activeMutation : nullptr;
    const GLuint programName = context->program(key, planted);
    context->targets.resize(scene.width, scene.height);
    t.setupMs = millisecondsSince(start);

    start = Clock::now();
    context->buffers.upload(scene, planted && planted->rotateTriangleNormals);
    context->uploadUniformBuffers(scene, planted);
    t.uploadMs = millisecondsSince(start);

    start = Clock::now();
    context->drawObjects(programName, planted, [this](std::size_t i) { context->bindObjectBlock(i); });
    t.drawMs = millisecondsSince(start);
}

void RasterRenderer::readBack(image::Frame& frame, RasterTimings& t) {
    const Clock::time_point start = Clock::now();
    readAovTargets(context->targets, frame, context->readbackStaging);
    t.readbackMs = millisecondsSince(start);
}

}  // namespace shadecheck::raster

namespace shadecheck::raster {

void RasterRenderer::buildUserProgram(const UserProgram& program) {
    ensureGlContext();
    if (!context) context = std::make_unique<Context>();
    context->userProgram(program);
}

image::Frame RasterRenderer::renderUserProgram(const scenes::Scene& scene, const UserProgram& program,
                                               bool fillUnusedLightSlots, RasterTimings* timings) {
    image::Frame frame = render(scene, scenes::ShadingMode::phong, timings);
    const Clock::time_point start = Clock::now();
    drawUserPass(scene, program, fillUnusedLightSlots, frame);
    frame.metadata()[std::string(image::aov::shadingKey)] = "shader " + program.fragment.path;
    if (timings) timings->drawMs += millisecondsSince(start);
    return frame;
}

image::Frame RasterRenderer::renderUserColors(const scenes::Scene& scene, const UserProgram& program,
                                              bool fillUnusedLightSlots) {
    image::Frame frame(scene.width, scene.height);
    for (std::string_view channel : image::aov::color) frame.addChannel(std::string(channel));
    frame.addChannel(std::string(image::aov::coverage));
    ensureGlContext();
    if (!context) context = std::make_unique<Context>();
    context->targets.resize(scene.width, scene.height);
    context->buffers.upload(scene, false);
    drawUserPass(scene, program, fillUnusedLightSlots, frame);
    frame.metadata()[std::string(image::aov::shadingKey)] = "shader " + program.fragment.path;
    return frame;
}

void RasterRenderer::drawUserPass(const scenes::Scene& scene, const UserProgram& program, bool fillUnusedLightSlots,
                                  image::Frame& frame) {
    const GLuint name = context->userProgram(program);
    setSceneUniforms(name, program, scene, fillUnusedLightSlots);
    context->drawObjects(name, nullptr, [&](std::size_t i) {
        setObjectUniforms(name, program, scene.camera, scene.objects[i]);
    });
    RenderTargets& targets = context->targets;
    targets.read(0, context->readbackStaging);
    targets.readDepth(context->depthStaging);
    const int w = scene.width;
    const int h = scene.height;
    std::array<float*, 4> planes{frame.channel(image::aov::color[0]).data(), frame.channel(image::aov::color[1]).data(),
                                 frame.channel(image::aov::color[2]).data(), frame.channel(image::aov::coverage).data()};
    for (int y = 0; y < h; ++y) {
        const std::size_t glRow = static_cast<std::size_t>(h - 1 - y) * static_cast<std::size_t>(w);  // GL's row 0 is the bottom
        for (int x = 0; x < w; ++x) {
            const std::size_t pixel = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
            const bool covered = context->depthStaging[glRow + static_cast<std::size_t>(x)] < 1.0f;
            for (int c = 0; c < 3; ++c) {
                planes[static_cast<std::size_t>(c)][pixel] = covered ? context->readbackStaging[4 * (glRow + static_cast<std::size_t>(x)) + static_cast<std::size_t>(c)] : 0.0f;
            }
            planes[3][pixel] = covered ? 1.0f : 0.0f;
        }
    }
}

}  // namespace shadecheck::raster
