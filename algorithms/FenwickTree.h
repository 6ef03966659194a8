#pragma once
// A Fenwick (binary indexed) tree: prefix sums over positions 0..size-1 with point updates, both
// O(log size). Used to count weighted inversions (DiagramCrossings) and ranks among a changing
// set (TrackOrderSweep). Plain value, not thread-safe for concurrent updates.

#include <cstddef>
#include <vector>

namespace coalesce::algorithms {

template <typename T> class FenwickTree {
public:
    explicit FenwickTree(std::size_t size = 0) : sums_(size + 1, T{}) {}

    // Every position back to zero, keeping `size` positions.
    void reset(std::size_t size) { sums_.assign(size + 1, T{}); }

    void add(std::size_t position, T value) {
        for (std::size_t i = position + 1; i < sums_.size(); i += i & (~i + 1))
            sums_[i] += value;
    }
    // The sum over positions [0, end).
    T prefixSum(std::size_t end) const {
        T sum{};
        for (std::size_t i = end; i > 0; i -= i & (~i + 1))
            sum += sums_[i];
        return sum;
    }

private:
    std::vector<T> sums_; // 1-based: sums_[i] covers (i - lowbit(i), i]
};

} // namespace coalesce::algorithms
