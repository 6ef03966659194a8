#pragma once
// Splitting a loop over [0, n) into consecutive slices on threads: for the plain data
// parallel passes (neighbour grids, density volumes) that need no task scheduler.

#include <cstddef>
#include <thread>
#include <vector>

namespace coalesce::model {

// Cores this process may run on: honours taskset and container CPU sets, which
// std::thread::hardware_concurrency() ignores.
unsigned usableCores();

// Runs body(first, end, slice) on `threads` consecutive slices of [0, n), one thread each,
// the calling thread taking slice 0; returns when all are done.
template <typename Body> void inSlices(std::size_t n, unsigned threads, const Body& body) {
    threads = threads == 0 ? 1 : threads;
    std::vector<std::jthread> workers;
    for (unsigned t = 1; t < threads; ++t)
        workers.emplace_back([&, t] { body(n * t / threads, n * (t + 1) / threads, t); });
    body(0, n / threads, 0u);
}

} // namespace coalesce::model
