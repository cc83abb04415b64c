#include "raytrace/teapot_surface.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <ostream>
#include <utility>
#include <vector>

#include "raytrace/ray_patch_newton.h"

namespace shadecheck::raytrace {

namespace {

// How far a root may lie outside [0, 1]^2 and still count as on its patch: the
// polynomial's extension there departs from the neighbour by O(slack * seam angle).
constexpr double onPatchSlack = 1e-7;

}  // namespace

double sampleNewellMeshGap(int level) {
    const double n = level;
    double gap = 0.0;
    const glm::dvec2 samples[4] = {{0.5, 0.0}, {0.5, 0.5}, {0.0, 0.5}, {1.0 / 3.0, 1.0 / 3.0}};
    for (int p = 0; p < scenes::teapotPatchCount; ++p) {
        const scenes::ControlNet& net = scenes::teapotControlNet(p);
        auto at = [&](glm::dvec2 grid) { return scenes::evaluatePatch(net, grid.x / n, grid.y / n); };
        for (int i = 0; i < level; ++i) {
            for (int j = 0; j < level; ++j) {
                // Triangles (a, b, c) and (a, c, d) of quad (i, j), as teapot.h lays them out.
                const glm::dvec2 a(j, i), b(j + 1, i), c(j + 1, i + 1), d(j, i + 1);
                const glm::dvec2 corners[2][3] = {{a, b, c}, {a, c, d}};
                for (const auto& t : corners) {
                    const glm::dvec3 p0 = at(t[0]).position, p1 = at(t[1]).position, p2 = at(t[2]).position;
                    for (glm::dvec2 w : samples) {
                        const glm::dvec3 onMesh = (1.0 - w.x - w.y) * p0 + w.x * p1 + w.y * p2;
                        const scenes::PatchSample s = at((1.0 - w.x - w.y) * t[0] + w.x * t[1] + w.y * t[2]);
                        const glm::dvec3 normal = glm::cross(s.du, s.dv);
                        const double length = glm::length(normal);
                        // At a collapsed edge the sag is measured where the normal exists.
                        if (length > 0.0) gap = std::max(gap, std::abs(glm::dot(onMesh - s.position, normal)) / length);
                    }
                }
            }
        }
    }
    return 1.5 * gap;
}

double newellMeshGap(int level) {
    // sampleNewellMeshGap(32), ~30 ms of a process's first exact build (exactTeapotLevel);
    // tests/test_teapot_surface.cpp recomputes it and requires the same bits.
    constexpr int level32 = 32;
    constexpr double level32Gap = 0x1.34e26007bf4c4p-9;  // 2.3566000198785592e-3
    if (level == level32) return level32Gap;
    static std::mutex lock;
    static std::map<int, double> known;
    std::lock_guard<std::mutex> guard(lock);
    if (auto found = known.find(level); found != known.end()) return found->second;
    return known[level] = sampleNewellMeshGap(level);
}

namespace {

// Where Newton continues after a root outside its patch: on the neighbour's shared edge,
// at the crossing's along-edge parameter. nullopt for an open or collapsed edge.
std::optional<scenes::PatchCoordinates> across(const scenes::PatchCoordinates& outside) {
    using scenes::PatchEdge;
    // The edge crossed furthest.
    const double over[4] = {-outside.v, outside.v - 1.0, -outside.u, outside.u - 1.0};
    const int crossed = static_cast<int>(std::max_element(over, over + 4) - over);
    const auto edge = static_cast<PatchEdge>(crossed);
    auto next = scenes::teapotNeighbour(outside.patch, edge);
    if (!next) return std::nullopt;
    double s = std::clamp(edge == PatchEdge::v0 || edge == PatchEdge::v1 ? outside.u : outside.v, 0.0, 1.0);
    if (next->reversed) s = 1.0 - s;
    switch (next->edge) {
    case PatchEdge::v0: return scenes::PatchCoordinates{next->patch, s, 0.0};
    case PatchEdge::v1: return scenes::PatchCoordinates{next->patch, s, 1.0};
    case PatchEdge::u0: return scenes::PatchCoordinates{next->patch, 0.0, s};
    case PatchEdge::u1: return scenes::PatchCoordinates{next->patch, 1.0, s};
    }
    return std::nullopt;
}

// The most a ~linear map stretches a length: its largest singular value, sqrt of the
// largest eigenvalue of A^T A, by power iteration (the matrix is 3x3; 64 steps settle
// it to double precision for any gap between eigenvalues above 1 in 1e3), plus 1e-6.
double largestStretch(const glm::dmat3& a) {
    const glm::dmat3 ata = glm::transpose(a) * a;
    glm::dvec3 x(0.6, 0.7, 0.4);
    double eigenvalue = 0.0;
    for (int k = 0; k < 64; ++k) {
        const glm::dvec3 y = ata * x;
        eigenvalue = glm::length(y);
        if (!(eigenvalue > 0.0)) return 0.0;
        x = y / eigenvalue;
    }
    return std::sqrt(eigenvalue) * (1.0 + 1e-6);
}

// One patch's grid points S(j/n, i/n) at the level, in Newell's frame: the plain (not
// inflated) mesh, searched for a better guess when Newton fails (grazingGuess), at index
// i (n + 1) + j. Computed the first time a grazing ray needs that patch: a frame needs a
// few patches' (the lecture scene 63 grazing rays), and all 32 took 7-10 ms of its trace.
const std::vector<glm::dvec3>& newellGrid(int level, int patch) {
    static std::mutex lock;
    static std::map<std::pair<int, int>, std::vector<glm::dvec3>> known;
    std::lock_guard<std::mutex> guard(lock);
    auto& grid = known[{level, patch}];
    if (grid.empty()) {
        grid.reserve(static_cast<std::size_t>(level + 1) * static_cast<std::size_t>(level + 1));
        for (int i = 0; i <= level; ++i)
            for (int j = 0; j <= level; ++j)
                grid.push_back(scenes::evaluatePatchPoint(scenes::teapotControlNet(patch), double(j) / level, double(i) / level));
    }
    return grid;
}

// A grazing ray enters the inflated mesh up to gap / sin(angle) before it meets the
// surface, and Newton from there can oscillate across the fold where the ray is
// tangent. The plain mesh's crossing lies past the fold, near the root: the triangles
// within `window` quads of the guess are intersected (Moller-Trumbore), and the crossing
// nearest the guess along the ray is the new guess.
std::optional<scenes::PatchCoordinates> grazingGuess(int level, const scenes::PatchCoordinates& at, glm::dvec3 o,
                                                     glm::dvec3 d, double t0) {
    constexpr int window = 8;
    const std::vector<glm::dvec3>& grid = newellGrid(level, at.patch);
    const int side = level + 1;
    auto point = [&](int i, int j) { return grid[static_cast<std::size_t>(i * side + j)]; };
    const int i0 = std::clamp(static_cast<int>(at.v * level), 0, level - 1);
    const int j0 = std::clamp(static_cast<int>(at.u * level), 0, level - 1);
    std::optional<scenes::PatchCoordinates> best;
    double bestDistance = 0.0;
    for (int i = std::max(0, i0 - window); i <= std::min(level - 1, i0 + window); ++i) {
        for (int j = std::max(0, j0 - window); j <= std::min(level - 1, j0 + window); ++j) {
            // teapot.h's quad (i, j): triangles (a, b, c) and (a, c, d), in (u, v) and space.
            const glm::dvec2 a(j, i), b(j + 1, i), c(j + 1, i + 1), e(j, i + 1);
            const glm::dvec2 corners[2][3] = {{a, b, c}, {a, c, e}};
            for (const auto& tri : corners) {
                const glm::dvec3 p0 = point(int(tri[0].y), int(tri[0].x)), p1 = point(int(tri[1].y), int(tri[1].x)),
                                 p2 = point(int(tri[2].y), int(tri[2].x));
                const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0, q = glm::cross(d, e2);
                const double det = glm::dot(e1, q);
                if (!(std::abs(det) > 0.0)) continue;
                const glm::dvec3 s = o - p0;
                const double b1 = glm::dot(s, q) / det;
                const glm::dvec3 r = glm::cross(s, e1);
                const double b2 = glm::dot(d, r) / det;
                if (b1 < 0.0 || b2 < 0.0 || b1 + b2 > 1.0) continue;
                const double distance = std::abs(glm::dot(e2, r) / det - t0);
                if (best && distance >= bestDistance) continue;
                const glm::dvec2 uv = ((1.0 - b1 - b2) * tri[0] + b1 * tri[1] + b2 * tri[2]) / double(level);
                best = scenes::PatchCoordinates{at.patch, uv.x, uv.y};
                bestDistance = distance;
            }
        }
    }
    return best;
}

bool onPatch(double u, double v) {
    return u >= -onPatchSlack && u <= 1.0 + onPatchSlack && v >= -onPatchSlack && v <= 1.0 + onPatchSlack;
}

}  // namespace

TeapotSurface makeTeapotSurface(const glm::dmat4& modelView, float size, int level) {
    TeapotSurface s;
    s.level = level;
    s.newellToEye = modelView * scenes::newellToTeapot(size);
    s.eyeToNewell = glm::inverse(s.newellToEye);
    s.normalToEye = glm::transpose(glm::dmat3(s.eyeToNewell));
    s.meshGap = largestStretch(glm::dmat3(s.newellToEye)) * newellMeshGap(level);
    return s;
}

std::optional<RefinedHit> refineTeapotHit(const TeapotSurface& surface, glm::dvec3 origin, glm::dvec3 direction,
                                          unsigned primID, double b1, double b2) {
    // The map is affine, so the ray's parameter t is the same in both frames.
    const glm::dvec3 o = glm::dvec3(surface.eyeToNewell * glm::dvec4(origin, 1.0));
    const glm::dvec3 d = glm::dmat3(surface.eyeToNewell) * direction;
    scenes::PatchCoordinates at = scenes::teapotPatchCoordinates(surface.level, primID, b1, b2);
    int iterations = 0;
    for (int patch = 0; patch < 3; ++patch) {
        const scenes::ControlNet& net = scenes::teapotControlNet(at.patch);
        auto root = solveRayPatch(net, o, d, at.u, at.v, surface.tolerance);
        if (!root && patch == 0) {
            const double t0 = glm::dot(scenes::evaluatePatch(net, at.u, at.v).position - o, d) / glm::dot(d, d);
            if (const auto guess = grazingGuess(surface.level, at, o, d, t0))
                root = solveRayPatch(net, o, d, guess->u, guess->v, surface.tolerance);
        }
        if (!root) return std::nullopt;
        iterations += root->iterations;
        if (!onPatch(root->u, root->v)) {
            auto next = across({at.patch, root->u, root->v});
            if (!next) return std::nullopt;
            at = *next;
            continue;
        }
        const scenes::PatchSample s = scenes::evaluatePatch(net, root->u, root->v);
        RefinedHit hit;
        hit.t = root->t;
        hit.position = glm::dvec3(surface.newellToEye * glm::dvec4(s.position, 1.0));
        hit.normal = glm::normalize(surface.normalToEye * scenes::outwardNormal(s, root->u, root->v));
        hit.where = {at.patch, root->u, root->v};
        hit.iterations = iterations;
        return hit;
    }
    return std::nullopt;
}

std::ostream& operator<<(std::ostream& out, const RefinedHit& hit) {
    return out << "t = " << hit.t << " at (" << hit.position.x << ", " << hit.position.y << ", " << hit.position.z
               << ") normal (" << hit.normal.x << ", " << hit.normal.y << ", " << hit.normal.z << ") on patch "
               << hit.where.patch << " (u, v) = (" << hit.where.u << ", " << hit.where.v << ") after "
               << hit.iterations << " steps";
}

}  // namespace shadecheck::raytrace
