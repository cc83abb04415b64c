// Messages of NotComparableError.
#include "compare/not_comparable.h"

#include <utility>

namespace shadecheck::compare {

namespace {

std::string bracketed(const std::vector<std::string>& names) {
    std::string text = "[";
    for (std::size_t i = 0; i < names.size(); ++i) text += (i ? " " : "") + names[i];
    return text + "]";
}

std::string sizeText(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

NotComparableError::NotComparableError(const std::string& message, Reason reason)
    : std::runtime_error(message), why(reason) {}

NotComparableError NotComparableError::sizes(int referenceWidth, int referenceHeight,
                                             int testWidth, int testHeight) {
    NotComparableError error("images differ in size: reference " +
                                 sizeText(referenceWidth, referenceHeight) + ", test " +
                                 sizeText(testWidth, testHeight),
                             Reason::size);
    error.refW = referenceWidth;
    error.refH = referenceHeight;
    error.testW = testWidth;
    error.testH = testHeight;
    return error;
}

NotComparableError NotComparableError::channels(const std::string& detail,
                                                std::vector<std::string> referenceChannels,
                                                std::vector<std::string> testChannels) {
    NotComparableError error(detail + ": reference " + bracketed(referenceChannels) +
                                 ", test " + bracketed(testChannels),
                             Reason::channels);
    error.refChannels = std::move(referenceChannels);
    error.testChannelNames = std::move(testChannels);
    return error;
}

}  // namespace shadecheck::compare
