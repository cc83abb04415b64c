// Assertions on ImageError messages, shared by the image I/O tests.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "image/image_error.h"

namespace shadecheck::test_support {

// The message of the ImageError fn throws; fails the test if it throws nothing.
template <typename Fn>
std::string imageErrorOf(Fn fn) {
    try {
        fn();
    } catch (const image::ImageError& error) {
        return error.what();
    }
    ADD_FAILURE() << "no ImageError thrown";
    return "";
}

// An ImageError message that starts with the path and gives a reason on one line.
inline void expectNamesPath(const std::string& message, const std::filesystem::path& path, const std::string& reason) {
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(reason), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

}  // namespace shadecheck::test_support
