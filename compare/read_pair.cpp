// Concurrent reading of a reference and a test image.
#include "compare/read_pair.h"

#include <future>

#include "image/png_io.h"

namespace shadecheck::compare {

FramePair readPair(const std::filesystem::path& reference, const std::filesystem::path& test) {
    std::future<image::Frame> testFrame =
        std::async(std::launch::async, [&test] { return image::readImage(test); });
    // If the reference throws, testFrame's destructor waits for the other thread, so no
    // thread outlives the call; the test's own error, if any, is then dropped.
    image::Frame referenceFrame = image::readImage(reference);
    return FramePair{std::move(referenceFrame), testFrame.get()};
}

}  // namespace shadecheck::compare
