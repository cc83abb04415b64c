#include "cli/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace shadecheck::cli {

ProgressBar::ProgressBar(std::string label) : label(std::move(label)), enabled(::isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
    if (drawn) std::fputc('\n', stderr);
}

void ProgressBar::update(std::size_t done, std::size_t total) {
    if (!enabled || total == 0) return;
    constexpr int width = 30;
    int filled = static_cast<int>(width * done / total);
    std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu", label.c_str(), filled, "==============================",
                 width - filled, "", done, total);
    std::fflush(stderr);
    drawn = true;
}

void StagedProgressBar::update(std::string_view next, std::size_t done, std::size_t total) {
    if (!bar || next != stage) {
        bar.reset();
        stage = std::string(next);
        bar.emplace(stage);
    }
    bar->update(done, total);
}

void StagedProgressBar::finish() { bar.reset(); }

}  // namespace shadecheck::cli
