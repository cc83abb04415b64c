// The fuzzer's bytes as a file, for readers that take a path.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace shadecheck::fuzz {

// One file per process, rewritten for every input (in /dev/shm when there is one, so
// the run does not wear a disk).
inline std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size, const std::string& extension) {
    static const std::filesystem::path dir =
        std::filesystem::exists("/dev/shm") ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path();
    static const std::filesystem::path path = dir / ("shadecheck-fuzz-" + std::to_string(::getpid()) + extension);
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                  static_cast<std::streamsize>(size));
    return path;
}

}  // namespace shadecheck::fuzz
