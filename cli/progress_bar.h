// A one-line progress bar on stderr, drawn only when stderr is a terminal (never in CI logs).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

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

// One bar per stage of staged work (verify/progress.h): a new stage ends the last bar
// and starts its own.
class StagedProgressBar {
public:
    void update(std::string_view stage, std::size_t done, std::size_t total);
    void finish();  // ends the current bar

private:
    std::string stage;
    std::optional<ProgressBar> bar;
};

}  // namespace shadecheck::cli
