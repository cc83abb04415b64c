// Everything one comparison of two frames measured, and its verdict.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "compare/detector.h"
#include "compare/error_stats.h"
#include "compare/pixel_classes.h"
#include "compare/thresholds.h"
#include "compare/verdict.h"

namespace shadecheck::compare {

// Error by cause (pixel_classes.h): present when both frames carry A, objectID, primID.
struct ClassBreakdown {
    ErrorStats interior;
    ErrorStats edge;
    ErrorStats coverage;
    ErrorStats background;
    ErrorStats seam;  // same-mesh comparisons only (pixel_classes.h); empty otherwise
    // The error beyond the reference's local slope (gradient_excess.h): CLASS.excess;
    // nullopt when no pixel is judged (an empty class; for seams, none continuous).
    std::optional<double> interiorExcess;
    std::optional<double> seamExcess;
    double specularRelativeError = 0.0;  // the excess's share of each pixel's lobe (CompareOptions)
    // Interior pixels measured on each shading layer's R, G, B instead of the compared
    // channels: keys "ambient", "diffuse", "specular", each present when both frames
    // carry that layer's three channels.
    std::map<std::string, ErrorStats> interiorTerms;

    const ErrorStats& of(PixelClass c) const;
};

// The shading-artifact detectors (highlights.h, faceting.h, light_pools.h): present
// when canDetect holds and the comparison is of shading (CompareOptions::detect).
struct Artifacts {
    DetectorResult missedHighlight;
    DetectorResult smearedHighlight;
    DetectorResult faceting;
    DetectorResult missedLightPool;
    DetectorResult smearedLightPool;
};

// Where traced effects change the image (light_pools.h): the effects comparison's
// regions instead of shading artifacts, named for the effect.
struct EffectChanges {
    DetectorResult shadow;
    DetectorResult reflection;
};

struct Result {
    int width = 0;
    int height = 0;
    std::vector<std::string> channels;         // compared, in order (channel_selection.h)
    std::vector<std::string> onlyInReference;  // not compared
    std::vector<std::string> onlyInTest;       // not compared

    ErrorStats overall;                       // every pixel; the verdict is taken from it
    std::optional<ClassBreakdown> classes;    // nullopt: the frames lack the id layers
    PixelClasses pixelClasses;                // row-major; empty when classes is nullopt
    std::optional<SurfaceMatch> surfaces;     // the rule the classes were decided by
    std::optional<Artifacts> artifacts;       // nullopt: the frames lack the needed layers
    std::optional<EffectChanges> effectChanges;  // for DetectorSet::effects instead of artifacts

    // The options this result was measured with, for the reports.
    Thresholds thresholds;
    DetectorOptions detectorOptions;

    Verdict verdict = Verdict::pass;
    std::vector<Reason> reasons;  // decide(): why it is not a pass
};

// Every kind of region the result carries, by its metric name (metrics.h): the five
// shading artifacts or the two effects, in that fixed order; empty when neither ran.
std::vector<std::pair<std::string_view, const DetectorResult*>> regionKinds(const Result& result);

// "Result{640x480 [R G B] fail: mean ... }" for test failure messages.
std::ostream& operator<<(std::ostream& out, const Result& result);

}  // namespace shadecheck::compare
