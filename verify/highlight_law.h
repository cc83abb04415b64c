// The highlight law: how often Gouraud misses a Blinn-Phong highlight, as a function of
// the shininess n and the vertex spacing Delta (`shadecheck sweep --shininess`).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "verify/sweep.h"

namespace shadecheck::verify {

// For small angles (N.H)^n = cos(theta)^n ~ exp(-n theta^2 / 2): the lobe's half
// width at half maximum is alpha = sqrt(2 ln 2 / n), so alpha scales as 1/sqrt(n), and
// whether a highlight falls between vertices spaced Delta apart should depend on
// Delta / alpha alone, i.e. on n Delta^2 (= 2 ln 2 (Delta / alpha)^2).
double lobeHalfWidth(double shininess);  // alpha, radians

// A sphere at tessellation level L has vertices every Delta = pi / (2 L) radians in
// both polar angle and azimuth (scenes/tessellation.h).
double vertexSpacing(int level);  // Delta, radians

struct HighlightLawOptions {
    std::vector<double> shininess{10, 30, 100, 300, 1000};
    std::vector<int> levels{2, 4, 8, 16, 32};
    // The highlight's peak is put at positionsPerSide^2 places spread evenly over one
    // cell of the mesh (between four vertices), so that the fraction missed averages
    // over where a highlight can fall.
    int positionsPerSide = 3;
    scenes::ParseOptions parse;  // the level is set per row
    compare::DetectorOptions detectors;
    MemoryCheck checkMemory;  // as SweepOptions::checkMemory
};

void validate(const HighlightLawOptions& options);  // throws std::invalid_argument

struct HighlightLawRow {
    double shininess = 0.0;
    int level = 0;
    double spacing = 0.0;        // Delta, radians
    double halfWidth = 0.0;      // alpha, radians
    double shininessTimesSpacingSquared = 0.0;  // n Delta^2
    int highlights = 0;          // renders (one highlight each)
    int missed = 0;              // renders in which missed_highlight found a region
    double missedFraction = 0.0;
    double peakKept = 0.0;       // mean over renders of Gouraud's peak specular / the true peak
};

// The scene must hold exactly one object, a `sphere`; its lights are replaced by one
// white directional light placed, per render, so that the true surface's peak (N = H)
// falls at the chosen point, and its material's specular is set to 1 and shininess to
// each n. Gouraud is compared with trace exact (the analytic sphere) by the
// missed_highlight detector. Throws std::invalid_argument when the scene has no single
// sphere, scenes::SceneError for a bad scene.
std::vector<HighlightLawRow> runHighlightLaw(const std::filesystem::path& scene, const HighlightLawOptions& options,
                                             const Progress& progress = {});

std::string formatLawTable(const std::vector<HighlightLawRow>& rows);
std::string lawCsv(const std::vector<HighlightLawRow>& rows);
// With the run's provenance record and the scene file's (provenance.h) as "provenance".
std::string lawJsonText(const std::vector<HighlightLawRow>& rows, const std::string& scene);

// Fraction missed against n Delta^2 (log x), one line per shininess: if the law
// holds, the lines fall onto one curve.
std::vector<report::PlotSeries> lawPlotSeries(const std::vector<HighlightLawRow>& rows);
report::PlotAxes lawPlotAxes(const std::string& scene);

}  // namespace shadecheck::verify
