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
// large images (a 3840x2160 float RGB ZIP EXR takes about 0.4 s of CPU to decode here,
// its statistics 0.15 s), and the two files are independent. Each read spreads its own
// chunks over every core too (image::readExr), so that one file finishing first leaves
// its cores to the other. Throws what readImage throws
// (image::ImageError naming the path); when both fail, the reference's error, so the
// message does not depend on which thread finished first.
FramePair readPair(const std::filesystem::path& reference, const std::filesystem::path& test);

}  // namespace shadecheck::compare
