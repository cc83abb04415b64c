// A pool of std::jthreads that lives for one runTasks call.
#include "compare/tasks.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace shadecheck::compare {

void runTasks(std::size_t tasks, unsigned threads, const std::function<void(std::size_t)>& task) {
    std::atomic<std::size_t> next{0};
    std::mutex failing;
    std::exception_ptr failure;
    auto work = [&] {
        for (std::size_t k = next++; k < tasks; k = next++) {
            try {
                task(k);
            } catch (...) {
                std::lock_guard<std::mutex> lock(failing);
                if (!failure) failure = std::current_exception();
                next = tasks;
            }
        }
    };
    const std::size_t helpers = std::max<std::size_t>(std::min<std::size_t>(threads, tasks), 1) - 1;
    std::vector<std::jthread> pool;
    for (std::size_t t = 0; t < helpers; ++t) {
        try {
            pool.emplace_back(work);
        } catch (const std::system_error&) {
            break;  // no more threads to be had: the running ones share the tasks
        }
    }
    work();
    for (std::jthread& thread : pool) thread.join();
    if (failure) std::rethrow_exception(failure);
}

unsigned threadsFor(std::size_t pixels, unsigned asked) {
    if (asked != 0) return asked;
    return pixels < parallelPixels ? 1u : std::max(std::thread::hardware_concurrency(), 1u);
}

}  // namespace shadecheck::compare
