// Runs body(i) for i in [0, count) on up to `threads` threads, handing out indices one at a time
// (rows of a frame, slices of a grid). Each index is processed exactly once, so results that
// depend only on their own index are the same for any thread count. If a thread cannot be
// started, the calling thread does the remaining work (no std::terminate from an unjoined thread).
#pragma once

#include <algorithm>
#include <atomic>
#include <system_error>
#include <thread>
#include <vector>

namespace texmap::reference {

template <typename Body>
void parallelFor(int count, int threads, const Body& body) {
    std::atomic<int> next{0};
    auto worker = [&] {
        for (int i = next++; i < count; i = next++) body(i);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min(threads, count); ++t) {
        try {
            pool.emplace_back(worker);
        } catch (const std::system_error&) {
            break;
        }
    }
    worker();
    for (std::thread& t : pool) t.join();
}

}  // namespace texmap::reference
