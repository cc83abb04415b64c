// Concurrent reading of a reference and a test image.
#include "compare/read_pair.h"

#include <future>

#include "image/png_io.h"
#include "image/sha256.h"

namespace shadecheck::compare {

FramePair readPair(const std::filesystem::path& reference, const std::filesystem::path& test) {
    std::future<image::Frame> testFrame =
        std::async(std::launch::async, [&test] { return image::readImage(test); });
    // If the reference throws, testFrame's destructor waits for the other thread, so no
    // thread outlives the call; the test's own error, if any, is then dropped.
    image::Frame referenceFrame = image::readImage(reference);
    return FramePair{std::move(referenceFrame), testFrame.get()};
}

std::array<InputRecord, 2> recordPair(const std::filesystem::path& reference, const std::filesystem::path& test,
                                      const FramePair& frames) {
    std::future<std::string> testHash = std::async(std::launch::async, [&test] { return image::fileSha256(test); });
    InputRecord referenceRecord{reference.string(), image::fileSha256(reference), frames.reference.metadata()};
    InputRecord testRecord{test.string(), testHash.get(), frames.test.metadata()};
    return {std::move(referenceRecord), std::move(testRecord)};
}

}  // namespace shadecheck::compare
