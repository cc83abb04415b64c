// An owned GL object name (buffer, texture, program, ...), deleted with its owner.
#pragma once

#include <utility>

namespace shadecheck::raster {

enum class GlKind { buffer, vertexArray, texture, framebuffer, renderbuffer, shader, program };

// Move-only. The GL context must be current when it is destroyed: raster/ uses one
// process-wide context that is never destroyed (see gl_context.h).
class GlObject {
public:
    GlObject() = default;
    GlObject(GlKind kind, unsigned int name) : kind(kind), name(name) {}
    ~GlObject() { reset(); }
    GlObject(GlObject&& other) noexcept
        : kind(other.kind), name(std::exchange(other.name, 0u)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            kind = other.kind;
            name = std::exchange(other.name, 0u);
        }
        return *this;
    }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;

    unsigned int get() const { return name; }
    explicit operator bool() const { return name != 0; }
    void reset();

    // glGen* / glCreate* of one object of the kind.
    static GlObject create(GlKind kind);

private:
    GlKind kind = GlKind::buffer;
    unsigned int name = 0;
};

}  // namespace shadecheck::raster
