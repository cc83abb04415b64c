#include "raster/user_pass.h"

#include <algorithm>
#include <array>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "raster/gl.h"
#include "raster/gl_check.h"
#include "raster/program.h"
#include "scenes/camera.h"
#include "scenes/light_order.h"

namespace shadecheck::raster {
namespace {

// The user's text goes to the driver as it is (its own #version first), so the
// driver's line numbers are the file's.
GlObject compile(GLenum stage, const UserShaderFile& file) {
    GlObject shader = compileShader(stage, file.text);
    GLint compiled = GL_FALSE;
    glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &compiled);
    if (compiled != GL_TRUE) {
        std::string log = locateDriverLog(shaderInfoLog(shader.get()), file.path);
        while (!log.empty() && log.back() == '\n') log.pop_back();
        throw UserShaderError(log.empty() ? file.path + ": failed to compile" : log);
    }
    return shader;
}

GLenum glType(UniformType type) {
    switch (type) {
        case UniformType::intType: return GL_INT;
        case UniformType::boolType: return GL_BOOL;
        case UniformType::floatType: return GL_FLOAT;
        case UniformType::vec3: return GL_FLOAT_VEC3;
        case UniformType::vec4: return GL_FLOAT_VEC4;
        case UniformType::vec3Or4: return GL_FLOAT_VEC4;
        case UniformType::mat3: return GL_FLOAT_MAT3;
        case UniformType::mat4: return GL_FLOAT_MAT4;
    }
    return GL_NONE;
}

bool typeFits(UniformType wanted, GLenum actual) {
    if (wanted == UniformType::vec3Or4) return actual == GL_FLOAT_VEC3 || actual == GL_FLOAT_VEC4;
    return glType(wanted) == actual;
}

std::string_view typeName(GLenum type) {
    switch (type) {
        case GL_INT: return "int";
        case GL_BOOL: return "bool";
        case GL_FLOAT: return "float";
        case GL_FLOAT_VEC2: return "vec2";
        case GL_FLOAT_VEC3: return "vec3";
        case GL_FLOAT_VEC4: return "vec4";
        case GL_FLOAT_MAT3: return "mat3";
        case GL_FLOAT_MAT4: return "mat4";
        case GL_INT_VEC3: return "ivec3";
        case GL_INT_VEC4: return "ivec4";
        default: return "another type";
    }
}

std::string_view typeName(UniformType type) {
    return type == UniformType::vec3Or4 ? "vec3 or vec4" : typeName(glType(type));
}

// The active uniform `name`'s type, GL_NONE when it is not active.
GLenum activeType(GLuint program, std::string_view name) {
    GLint count = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
    std::array<char, 256> buffer{};
    for (GLint i = 0; i < count; ++i) {
        GLint size = 0;
        GLenum type = GL_NONE;
        GLsizei length = 0;
        glGetActiveUniform(program, static_cast<GLuint>(i), static_cast<GLsizei>(buffer.size()), &length, &size, &type,
                           buffer.data());
        std::string active(buffer.data(), static_cast<std::size_t>(length));
        if (active.ends_with("[0]")) active.resize(active.size() - 3);
        if (active == name) return type;
    }
    return GL_NONE;
}

// Each setter does nothing for a uniform the program does not use (location -1).
void setInt(GLuint program, const char* name, int value) {
    const GLint location = glGetUniformLocation(program, name);
    if (location >= 0) glUniform1i(location, value);
}
void setFloat(GLuint program, const char* name, float value) {
    const GLint location = glGetUniformLocation(program, name);
    if (location >= 0) glUniform1f(location, value);
}
void setVec3(GLuint program, const char* name, glm::vec3 value) {
    const GLint location = glGetUniformLocation(program, name);
    if (location >= 0) glUniform3fv(location, 1, glm::value_ptr(value));
}
void setVec4s(GLuint program, const char* name, const glm::vec4* values, int count) {
    const GLint location = glGetUniformLocation(program, name);
    if (location >= 0) glUniform4fv(location, count, glm::value_ptr(values[0]));
}
void setVec4(GLuint program, const char* name, glm::vec3 rgb) {
    const glm::vec4 value(rgb, 1.0f);
    setVec4s(program, name, &value, 1);
}
void setMat4(GLuint program, const char* name, const glm::mat4& value) {
    const GLint location = glGetUniformLocation(program, name);
    if (location >= 0) glUniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(value));
}
void setMat3(GLuint program, const char* name, const glm::mat3& value) {
    const GLint location = glGetUniformLocation(program, name);
    if (location >= 0) glUniformMatrix3fv(location, 1, GL_FALSE, glm::value_ptr(value));
}
// `color` is vec3 in hw2's program and vec4 in some students' (either is accepted).
void setColor(GLuint program, glm::vec3 rgb) {
    if (activeType(program, "color") == GL_FLOAT_VEC3) {
        setVec3(program, "color", rgb);
    } else {
        setVec4(program, "color", rgb);
    }
}

// The probe's light for the slots past numused: nonzero, directional, not unit.
constexpr glm::vec4 probePosition{0.3f, 0.6f, 0.9f, 0.0f};
constexpr glm::vec4 probeColor{0.7f, 0.6f, 0.5f, 1.0f};

}  // namespace

GlObject buildUserProgram(const UserProgram& user) {
    GlObject vertex = compile(GL_VERTEX_SHADER, user.vertex);
    GlObject fragment = compile(GL_FRAGMENT_SHADER, user.fragment);
    GlObject program = GlObject::create(GlKind::program);
    glAttachShader(program.get(), vertex.get());
    glAttachShader(program.get(), fragment.get());
    glBindFragDataLocation(program.get(), 0, "fragColor");
    glLinkProgram(program.get());
    GLint linked = GL_FALSE;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &linked);
    checkGl("glLinkProgram");
    if (linked != GL_TRUE) {
        std::string log = programInfoLog(program.get());
        std::replace(log.begin(), log.end(), '\n', ' ');
        throw UserShaderError(user.fragment.path + ": failed to link with " + user.vertex.path + ": " + log);
    }
    glDetachShader(program.get(), vertex.get());
    glDetachShader(program.get(), fragment.get());
    for (const InterfaceUniform& u : interfaceUniforms(user.shaderInterface)) {
        const GLenum actual = activeType(program.get(), u.name);
        if (actual != GL_NONE && !typeFits(u.type, actual)) {
            throw UserShaderError(user.fragment.path + ": uniform '" + std::string(u.name) + "' is " +
                                  std::string(typeName(actual)) + " in the program but " + std::string(typeName(u.type)) +
                                  " in the " + std::string(toString(user.shaderInterface)) +
                                  " interface (docs/SHADER_INTERFACES.md)");
        }
    }
    checkGl("checking the user program's uniforms");
    return program;
}

void setSceneUniforms(GLuint program, const UserProgram& user, const scenes::Scene& scene, bool fillUnusedSlots) {
    glUseProgram(program);
    setMat4(program, "projection", scene.camera.projection);
    const std::vector<std::size_t> order = scenes::lightSumOrder(scene.lights);
    if (user.shaderInterface == ShaderInterface::hw2) {
        std::array<glm::vec4, hw2LightSlots> positions{};
        std::array<glm::vec4, hw2LightSlots> colors{};
        const int used = static_cast<int>(std::min<std::size_t>(order.size(), hw2LightSlots));
        for (int slot = 0; slot < used; ++slot) {
            const scenes::Light& light = scene.lights[order[static_cast<std::size_t>(slot)]];
            positions[static_cast<std::size_t>(slot)] = light.type == scenes::LightType::directional
                                                           ? glm::vec4(light.declaredDirection, 0.0f)
                                                           : glm::vec4(light.position, 1.0f);
            colors[static_cast<std::size_t>(slot)] = glm::vec4(light.color, 1.0f);
        }
        for (int slot = used; fillUnusedSlots && slot < hw2LightSlots; ++slot) {
            positions[static_cast<std::size_t>(slot)] = probePosition;
            colors[static_cast<std::size_t>(slot)] = probeColor;
        }
        setVec4s(program, "lightposn", positions.data(), hw2LightSlots);
        setVec4s(program, "lightcolor", colors.data(), hw2LightSlots);
        setInt(program, "numused", used);
        setInt(program, "enablelighting", 1);
    } else {
        // light0 the directional light, light1 the point light; an absent one is black.
        glm::vec3 direction(0.0f, 0.0f, 1.0f);
        glm::vec4 directionColor(0.0f);
        glm::vec4 position(0.0f, 0.0f, 0.0f, 1.0f);
        glm::vec4 positionColor(0.0f);
        for (const scenes::Light& light : scene.lights) {
            if (light.type == scenes::LightType::directional) {
                direction = light.declaredDirection;
                directionColor = glm::vec4(light.color, 1.0f);
            } else {
                position = glm::vec4(light.position, 1.0f);
                positionColor = glm::vec4(light.color, 1.0f);
            }
        }
        setVec3(program, "light0dirn", direction);
        setVec4s(program, "light0color", &directionColor, 1);
        setVec4s(program, "light1posn", &position, 1);
        setVec4s(program, "light1color", &positionColor, 1);
        setInt(program, "islight", 1);
        setInt(program, "istex", 0);
    }
    checkGl("setting the user program's scene uniforms");
}

void setObjectUniforms(GLuint program, const UserProgram& user, const scenes::Camera& camera,
                       const scenes::Object& object) {
    const glm::mat4 modelView = scenes::modelViewMatrix(camera.view, object.model);
    const scenes::Material& m = object.material;
    setMat4(program, "modelview", modelView);
    setVec4(program, "diffuse", m.diffuse);
    setVec4(program, "specular", m.specular);
    setFloat(program, "shininess", m.shininess);
    setColor(program, m.diffuse);
    if (user.shaderInterface == ShaderInterface::hw2) {
        setVec4(program, "ambient", m.ambient);
        setVec4(program, "emission", m.emission);
    } else {
        // The lecture has no emission: its ambient carries the formula's whole constant part.
        setVec4(program, "ambient", m.ambient + m.emission);
        setMat3(program, "normalmatrix", scenes::normalMatrix(modelView));
    }
    checkGl("setting the user program's object uniforms");
}

}  // namespace shadecheck::raster
