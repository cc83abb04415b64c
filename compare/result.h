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
    // Interior pixels measured on each shading layer's R, G, B instead of the compared
    // channels: keys "ambient", "diffuse", "specular", each present when both frames
    // carry that layer's three channels.
    std::map<std::string, ErrorStats> interiorTerms;

    const ErrorStats& of(PixelClass c) const;
};

// The three detectors (highlights.h, faceting.h): present when canDetect holds.
struct Artifacts {
    DetectorResult missedHighlight;
    DetectorResult smearedHighlight;
    DetectorResult faceting;
};

struct Result {
    int width = 0;
    int height = 0;
    std::vector<std::string> channels;         // compared, in order (channel_selection.h)
    std::vector<std::string> onlyInReference;  // not compared
    std::vector<std::string> onlyInTest;       // not compared

    ErrorStats overall;                       // every pixel; the verdict is taken from it
    std::optional<ClassBreakdown> classes;    // nullopt: the frames lack the id layers
    std::vector<PixelClass> pixelClasses;     // row-major; empty when classes is nullopt
    std::optional<Artifacts> artifacts;       // nullopt: the frames lack the needed layers

    // The options this result was measured with, for the reports.
    Thresholds thresholds;
    DetectorOptions detectorOptions;

    Verdict verdict = Verdict::pass;
    std::vector<Reason> reasons;  // decide(): why it is not a pass
};

// "Result{640x480 [R G B] fail: mean ... }" for test failure messages.
std::ostream& operator<<(std::ostream& out, const Result& result);

}  // namespace shadecheck::compare
