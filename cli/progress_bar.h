// A one-line progress bar on stderr, drawn only when stderr is a terminal (never in CI logs).
#pragma once

#include <cstddef>
#include <string>

namespace shadecheck::cli {

class ProgressBar {
public:
    explicit ProgressBar(std::string label);
    ~ProgressBar();  // ends the line it drew, if any
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    void update(std::size_t done, std::size_t total);

private:
    std::string label;
    bool enabled;
    bool drawn = false;
};

}  // namespace shadecheck::cli
