// The entry points raster/ calls, as a table loaded from libOSMesa on first use
// (gl_library.cpp); raster/gl.h makes each call go through it.
#pragma once

// Why loaded, not linked: libOSMesa brings LLVM, whose loading costs a process about
// 60 ms here (an empty program linked with -lOSMesa starts in 62 ms of CPU, 1.3 ms
// without it); linked, every command paid it, even `info`, `compare` and a trace-only
// render, and verify could not do it beside its traces. The prototypes are declared only for decltype below: nothing links a gl*
// symbol, so a call to an entry point missing from the list fails the link. The library
// is loaded alone (RTLD_LOCAL; the system libGL, whose entry points would shadow
// OSMesa's, is never loaded).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/osmesa.h>
#include <GL/glext.h>

// X(name) for each entry point raster/ calls.
#define SHADECHECK_GL_ENTRY_POINTS(X)                                                        \
    X(OSMesaCreateContextAttribs) X(OSMesaMakeCurrent) X(OSMesaDestroyContext)               \
    X(glActiveTexture) X(glAttachShader) X(glBindBuffer) X(glBindBufferBase)                 \
    X(glBindBufferRange) X(glBindFragDataLocation) X(glBindFramebuffer)                      \
    X(glBindRenderbuffer) X(glBindTexture) X(glBindVertexArray) X(glBufferData)              \
    X(glBufferSubData) X(glCheckFramebufferStatus) X(glClearBufferfv) X(glCompileShader)     \
    X(glCreateProgram) X(glCreateShader) X(glDeleteBuffers) X(glDeleteFramebuffers)          \
    X(glDeleteProgram) X(glDeleteRenderbuffers) X(glDeleteShader) X(glDeleteTextures)        \
    X(glDeleteVertexArrays) X(glDepthFunc) X(glDepthMask) X(glDetachShader) X(glDisable)     \
    X(glDrawArrays) X(glDrawBuffers) X(glDrawElementsBaseVertex) X(glEnable)                 \
    X(glEnableVertexAttribArray) X(glFinish) X(glFramebufferRenderbuffer) X(glGenBuffers)    \
    X(glGenFramebuffers) X(glGenRenderbuffers) X(glGenTextures) X(glGenVertexArrays)         \
    X(glGetActiveUniform) X(glGetActiveUniformBlockiv) X(glGetActiveUniformsiv)              \
    X(glGetError) X(glGetFragDataLocation) X(glGetIntegerv) X(glGetProgramBinary)           \
    X(glGetProgramInfoLog) X(glGetProgramiv) X(glGetShaderInfoLog) X(glGetShaderiv)         \
    X(glGetString) X(glGetUniformBlockIndex) X(glGetUniformIndices) X(glGetUniformLocation) \
    X(glLinkProgram) X(glPixelStorei) X(glProgramBinary) X(glProgramParameteri)             \
    X(glProvokingVertex) X(glReadBuffer) X(glReadPixels) X(glRenderbufferStorage)           \
    X(glScissor) X(glShaderSource) X(glTexImage2D) X(glTexParameteri)                       \
    X(glUniform1f) X(glUniform1i) X(glUniform3fv) X(glUniform4fv) X(glUniformBlockBinding)  \
    X(glUniformMatrix3fv) X(glUniformMatrix4fv) X(glUseProgram) X(glVertexAttribPointer)     \
    X(glViewport)

namespace shadecheck::raster {

// The loaded entry points, each typed as its prototype.
struct GlEntryPoints {
#define SHADECHECK_GL_POINTER(name) decltype(&::name) name = nullptr;
    SHADECHECK_GL_ENTRY_POINTS(SHADECHECK_GL_POINTER)
#undef SHADECHECK_GL_POINTER
};

// Loads libOSMesa and its entry points on the first call (thread-safe; later calls only
// return). Throws std::runtime_error naming the library when it or an entry point is
// missing.
const GlEntryPoints& glEntryPoints();

}  // namespace shadecheck::raster
