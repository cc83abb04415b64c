// Primary rays through GL's pixel centres, in eye space.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "raytrace/lanes.h"
#include "scenes/scene.h"

namespace shadecheck::raytrace {

// The primary rays of one packet: a 4 x 4 block of pixels.
struct PrimaryRays {
    LaneVectors direction;  // as CameraRays::direction
    LaneMask active;        // the lane's pixel lies in the image
};

// The ray through the centre of pixel (x, y), row 0 at the top, found by inverting
// the scene's own projection, so the tracer samples exactly the image-plane points GL
// rasterizes (gl_FragCoord = (x + 0.5, y + 0.5) with y up; PLATFORM_FACTS.md):
//     ndc = ((x + 0.5) / w * 2 - 1,  1 - (y + 0.5) / h * 2)
//     v   = inverse(projection) * (ndc.x, ndc.y, -1, 1)     (a point on the near plane)
// The eye is the origin of eye space, where both engines shade, so the view matrix is
// applied to the geometry instead (see eye_scene.h). For a perspective projection the
// line through the near and far points passes through the eye; the direction is
// scaled to d.z = -1, so the ray parameter t is the eye-space depth and GL's clipping
// to [zNear, zFar] is the ray interval [tnear, tfar].
class CameraRays {
public:
    CameraRays(const scenes::Camera& camera, int width, int height);

    // Not unit length: z = -1 exactly.
    glm::vec3 direction(int x, int y) const {
        const std::size_t column = static_cast<std::size_t>(x);
        return through(columnX[column], columnY[column], columnZ[column], rowTerm[static_cast<std::size_t>(y)]);
    }
    // The block whose top-left pixel is (x0, y0): lane i is pixel (x0 + i % 4, y0 + i / 4),
    // inactive where that lies outside the image.
    void block(int x0, int y0, PrimaryRays& rays) const;
    float tnear() const { return zNear; }
    float tfar() const { return zFar; }
    int width() const { return columns; }
    int height() const { return static_cast<int>(rowTerm.size()); }

private:
    // v = ndc.x * c0 + ndc.y * c1 + (c3 - c2) for the columns c of inverse(projection),
    // split into a part per column and a part per row; v.w cancels in v.xyz / -v.z.
    static glm::vec3 through(double columnX, double columnY, double columnZ, glm::dvec3 row) {
        const glm::dvec3 v(columnX + row.x, columnY + row.y, columnZ + row.z);
        double scale = -1.0 / v.z;  // one division: the rounding it adds (1e-16) is lost in the float
        return glm::vec3(static_cast<float>(v.x * scale), static_cast<float>(v.y * scale), -1.0f);
    }

    // ndc.x(x) * c0, a component at a time, so that a block's four columns are adjacent;
    // padded to a multiple of 4 columns (copies of the last) so that a block at the
    // right edge reads within them.
    std::vector<double> columnX, columnY, columnZ;
    std::vector<glm::dvec3> rowTerm;  // ndc.y(y) * c1 + c3 - c2
    int columns;
    float zNear;
    float zFar;
};

}  // namespace shadecheck::raytrace
