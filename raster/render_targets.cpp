#include "raster/render_targets.h"

#include <stdexcept>
#include <string>

#include "raster/gl.h"
#include "raster/gl_check.h"

namespace shadecheck::raster {

RenderTargets::RenderTargets(int attachmentCount) {
    if (attachmentCount < 1) throw std::invalid_argument("RenderTargets needs at least one attachment");
    GLint maxDrawBuffers = 0;
    glGetIntegerv(GL_MAX_DRAW_BUFFERS, &maxDrawBuffers);
    if (attachmentCount > maxDrawBuffers) {
        throw std::runtime_error("the GL offers " + std::to_string(maxDrawBuffers) + " draw buffers, " +
                                 std::to_string(attachmentCount) + " are needed");
    }
    framebuffer = GlObject::create(GlKind::framebuffer);
    for (int i = 0; i < attachmentCount; ++i) colors.push_back(GlObject::create(GlKind::renderbuffer));
    depth = GlObject::create(GlKind::renderbuffer);
}

void RenderTargets::resize(int width, int height) {
    if (width <= allocatedWidth && height <= allocatedHeight) {
        w = width;
        h = height;
        return;
    }
    // Made at the frame's size, not the larger of each side: 16384x512 then 512x16384
    // must not hold 16384x16384 (the memory estimate counts one frame's, README "Memory").
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.get());
    for (std::size_t i = 0; i < colors.size(); ++i) {
        glBindRenderbuffer(GL_RENDERBUFFER, colors[i].get());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i),
                                  GL_RENDERBUFFER, colors[i].get());
    }
    glBindRenderbuffer(GL_RENDERBUFFER, depth.get());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.get());
    checkGl("allocating the render targets");
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("the framebuffer is incomplete (status " + glErrorName(status) + ") at " +
                                 std::to_string(width) + "x" + std::to_string(height));
    }
    allocatedWidth = w = width;
    allocatedHeight = h = height;
}

void RenderTargets::bindAndClear(std::span<const glm::vec4> clearColors) {
    if (clearColors.size() != colors.size()) throw std::invalid_argument("one clear color per attachment");
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.get());
    std::vector<GLenum> drawBuffers;
    for (std::size_t i = 0; i < colors.size(); ++i) {
        drawBuffers.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
    }
    glDrawBuffers(static_cast<GLsizei>(drawBuffers.size()), drawBuffers.data());
    // The viewport puts the frame in the corner, with the same window coordinates (and
    // so the same gl_FragCoord) as attachments of its own size; the scissor keeps the
    // clears (and any fragment a guard band would let through) inside it.
    glViewport(0, 0, w, h);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, w, h);
    for (std::size_t i = 0; i < colors.size(); ++i) {
        glClearBufferfv(GL_COLOR, static_cast<GLint>(i), &clearColors[i].x);
    }
    const float farDepth = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &farDepth);
    checkGl("binding and clearing the render targets");
}

void RenderTargets::read(int attachment, ReadbackBuffer& rgba) const {
    rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer.get());
    glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(attachment));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
    checkGl("glReadPixels of color attachment " + std::to_string(attachment));
}

void RenderTargets::readDepth(ReadbackBuffer& depthValues) const {
    depthValues.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depthValues.data());
    checkGl("glReadPixels of the depth buffer");
}

}  // namespace shadecheck::raster
