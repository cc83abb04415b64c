// Reads the two images of a comparison at the same time.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>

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

// What a comparison knows of one input, for its record (README, "Provenance"): the path
// as given, the SHA-256 of the file's bytes (`sha256sum` prints the same) and the
// string attributes its header carried (an EXR's, a shadecheck render's provenance
// among them; none for PNG or JPEG).
struct InputRecord {
    std::string path;
    std::string sha256;
    std::map<std::string, std::string> attributes;
};

// The records of a pair readPair read, both files hashed at once (two 92 MB EXRs add
// 0.2 to 0.4 s to a 0.3 s comparison here). Throws image::FileError when a file can no
// longer be read.
std::array<InputRecord, 2> recordPair(const std::filesystem::path& reference, const std::filesystem::path& test,
                                      const FramePair& frames);

}  // namespace shadecheck::compare
