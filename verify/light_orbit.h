// A scene's first light swung along an arc in front of the camera, frame by frame: the
// motion study of `shadecheck report --orbit-light N`, where Gouraud's highlight pops in
// and out as it crosses the mesh while Phong's glides.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "image/frame.h"
#include "scenes/scene.h"

namespace shadecheck::verify {

// The arc. The light turns about the camera's vertical axis (eye-space y) through the
// point the camera looks at (Camera::center), which keeps its elevation above the
// eye's horizontal plane and, for point and spot lights, its distance from that axis;
// a spot light's beam turns with it. Its azimuth, measured about that axis from the
// direction towards the eye (eye-space +z) and positive to the right (+x), goes from
// -maxAzimuthDegrees to +maxAzimuthDegrees in `frames` equal steps: the light sweeps
// from the camera's left to its right across the front of the scene, so a directional
// light's highlight (where N = H, halfway between the light and the eye) crosses the
// object at half those angles. A light on the axis itself (straight above or below
// that point) cannot turn and stays where it is.
struct LightOrbit {
    int frames = 24;
    double maxAzimuthDegrees = 75.0;
};

// Throws std::invalid_argument naming the field: frames < 1 or > 1000, the angle not
// in (0, 180].
void validate(const LightOrbit& orbit);

// Frame i's azimuth, degrees: -max + 2 max i / (frames - 1); 0 for a single frame.
double orbitAzimuthDegrees(const LightOrbit& orbit, int frame);

// The light at that azimuth. center is the camera's look-at point in eye space.
scenes::Light orbitLight(const scenes::Light& light, const glm::vec3& center, double azimuthDegrees);

// Specular luminance (linear) that counts as highlight for highlightBox: 0.02, about
// five 8-bit levels, well below any highlight's peak and above the implementation error.
inline constexpr double highlightLevel = 0.02;

// What one frame of the orbit rendered.
struct OrbitFrame {
    int index = 0;
    double azimuthDegrees = 0.0;
    // The rasterizer's render in each mode asked for, in order, and each one's peak
    // specular luminance over covered pixels (compare::specularLuminance).
    std::vector<std::pair<scenes::ShadingMode, image::Frame>> renders;
    std::vector<double> peakSpecular;
    // The same peak on the true surface (trace exact), the highlight the modes should show.
    std::optional<double> exactPeakSpecular;
    // The bounding box (x0, y0, x1, y1, inclusive) of the pixels where some render's
    // specular luminance is at least highlightLevel: where the highlights are, for a
    // view that frames them. nullopt when there are none.
    std::optional<std::array<int, 4>> highlightBox;
};

// Renders every frame of the orbit of scene.lights[0] with the rasterizer in each mode
// and, when traceExact, with the tracer in mode exact (effects the rasterizer cannot
// show left out), calling sink once per frame in order; the frames are not kept, so a
// long orbit needs no more memory than one frame. Throws std::invalid_argument for a
// bad orbit or a scene without lights.
void renderLightOrbit(const scenes::Scene& scene, const LightOrbit& orbit,
                      const std::vector<scenes::ShadingMode>& modes, bool traceExact,
                      const std::function<void(const OrbitFrame&)>& sink,
                      const std::function<void(std::size_t done, std::size_t total)>& progress = {});

// The smallest and largest of a value over the orbit's frames.
struct PeakRange {
    double low = 0.0;
    double high = 0.0;
    double spread() const { return high - low; }
};
// The range of values (empty: {0, 0}).
PeakRange rangeOf(const std::vector<double>& values);

// The tessellation levels an orbit may be rendered at when none is asked for: the
// scene's own and the coarser of 2, 3, 4, 6, 8, 12, 16 (finest first); the scene's own
// alone when tessellation does not apply to it (Scene::tessellationApplies).
std::vector<int> orbitLevelCandidates(const scenes::Scene& scene);
// The finer levels to try when Gouraud shows no highlight at any of those (the lobe's
// track lies between vertex rows at every coarse level): 4, 6, 8, 12 above the scene's.
std::vector<int> finerOrbitLevels(const scenes::Scene& scene);

// Of the candidates, the level at which Gouraud's peak specular varies most over the
// orbit (the largest spread of OrbitFrame::peakSpecular in Gouraud), where its highlight
// pops: the lecture's point. The first (finest) wins a tie. sceneAt(level) gives the
// scene at that level; probe is the orbit rendered to measure it (Gouraud and Phong, no
// trace). Returns each candidate's Gouraud peaks, the level chosen and, at that level,
// the union of the frames' highlight boxes (OrbitFrame::highlightBox).
struct OrbitLevelChoice {
    int level = 0;
    std::vector<std::pair<int, PeakRange>> gouraudPeaks;  // per candidate, in order
    std::optional<std::array<int, 4>> highlights;
};
OrbitLevelChoice chooseOrbitLevel(const std::vector<int>& candidates,
                                  const std::function<scenes::Scene(int level)>& sceneAt, const LightOrbit& probe);

// One sentence on what the orbit's frames show, computed from their peaks: Gouraud's
// and Phong's peak ranges ("Gouraud's peak 0.02-0.98, Phong's 0.97-1.00") and whether
// Gouraud's highlight pops (its spread is at least popSpread and twice Phong's), never
// shows (its highest peak under the detectors' highlight threshold) or glides as Phong's.
inline constexpr double popSpread = 0.1;
std::string orbitSummary(const PeakRange& gouraud, const PeakRange& phong, const std::optional<PeakRange>& exact,
                         double highlightThreshold);

}  // namespace shadecheck::verify
