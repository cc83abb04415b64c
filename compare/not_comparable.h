// Two images that cannot be compared: their sizes differ, or their channels do not match.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace shadecheck::compare {

// Thrown by compare() before any pixel is read; cli/ turns it into exit code 3. what()
// is one line giving both sizes or both channel lists (no file names: the library does
// not know them, the caller prefixes them), e.g.
//   "images differ in size: reference 640x480, test 320x240"
//   "no channel in common: reference [R G B], test [X Y Z]"
//   "channel specular.R is missing from the test: reference [R G B], test [R G B A]"
class NotComparableError : public std::runtime_error {
public:
    enum class Reason { size, channels };

    static NotComparableError sizes(int referenceWidth, int referenceHeight, int testWidth,
                                    int testHeight);
    // detail: "no channel in common" or "channel X is missing from the test", ...
    static NotComparableError channels(const std::string& detail,
                                       std::vector<std::string> referenceChannels,
                                       std::vector<std::string> testChannels);

    Reason reason() const { return why; }
    int referenceWidth() const { return refW; }
    int referenceHeight() const { return refH; }
    int testWidth() const { return testW; }
    int testHeight() const { return testH; }
    const std::vector<std::string>& referenceChannels() const { return refChannels; }
    const std::vector<std::string>& testChannels() const { return testChannelNames; }

private:
    NotComparableError(const std::string& message, Reason reason);

    Reason why;
    int refW = 0, refH = 0, testW = 0, testH = 0;
    std::vector<std::string> refChannels, testChannelNames;
};

}  // namespace shadecheck::compare
