// Independent pieces of work shared out over a few threads, in a fixed order.
#pragma once

#include <cstddef>
#include <functional>

namespace shadecheck::compare {

// Runs task(0) .. task(tasks - 1), each exactly once, on up to `threads` threads (the
// calling one included), taking tasks in increasing order as threads become free. If a
// task throws, the remaining tasks are skipped and the first exception is rethrown here,
// after every thread has stopped. Results stay deterministic when each task writes only
// its own outputs.
void runTasks(std::size_t tasks, unsigned threads, const std::function<void(std::size_t)>& task);

// Below this many pixels work runs on the calling thread: starting threads would cost
// more than they save (a 4K frame has 8.3M pixels; our tests' frames a few dozen).
inline constexpr std::size_t parallelPixels = std::size_t{1} << 18;

// The threads for a frame of `pixels` when `asked` were asked for (0: one per core from
// parallelPixels pixels on, else 1).
unsigned threadsFor(std::size_t pixels, unsigned asked);

}  // namespace shadecheck::compare
