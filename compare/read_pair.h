// Reads the two images of a comparison at the same time.
#pragma once

#include <filesystem>

#include "image/frame.h"

namespace shadecheck::compare {

struct FramePair {
    image::Frame reference;
    image::Frame test;
};

// image::readImage of both paths, on two threads: decoding dominates the comparison of
// large images (a 3840x2160 float RGB EXR takes 0.4-1.5 s to read here, its statistics
// 0.2 s), and the two files are independent. Throws what readImage throws
// (image::ImageError naming the path); when both fail, the reference's error, so the
// message does not depend on which thread finished first.
FramePair readPair(const std::filesystem::path& reference, const std::filesystem::path& test);

}  // namespace shadecheck::compare
