#pragma once
// Disjoint sets over particle indices 0..n-1 for connected components of a bond graph.
// unite() and find() may be called from several threads at once (lock-free); the resulting
// partition does not depend on the order or the threads of the calls.

#include <atomic>
#include <cstdint>
#include <numeric>
#include <vector>

namespace coalesce::algorithms {

class UnionFind {
public:
    explicit UnionFind(std::size_t n) : parent_(n) {
        std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
    }

    std::uint32_t find(std::uint32_t x) {
        for (;;) {
            const std::uint32_t up = load(x);
            if (up == x)
                return x;
            // Path halving keeps the trees shallow. Only roots are ever re-linked and any
            // ancestor is a valid parent, so a racing write can only leave a longer path.
            const std::uint32_t grand = load(up);
            if (grand != up)
                std::atomic_ref(parent_[x]).store(grand, std::memory_order_relaxed);
            x = grand;
        }
    }

    void unite(std::uint32_t a, std::uint32_t b) {
        for (;;) {
            a = find(a);
            b = find(b);
            if (a == b)
                return;
            // Linking the larger root below the smaller one makes parents decrease along
            // every path, so no cycle can form however the threads interleave.
            if (a < b)
                std::swap(a, b);
            std::uint32_t expected = a;
            if (std::atomic_ref(parent_[a])
                    .compare_exchange_strong(expected, b, std::memory_order_acq_rel))
                return;
        }
    }

    // Representative of every element, as ClusterLabels expects. Call once all unions are done.
    std::vector<std::uint32_t> representatives() {
        std::vector<std::uint32_t> out(parent_.size());
        for (std::size_t i = 0; i < parent_.size(); ++i)
            out[i] = find(static_cast<std::uint32_t>(i));
        return out;
    }

private:
    std::uint32_t load(std::uint32_t x) {
        return std::atomic_ref(parent_[x]).load(std::memory_order_acquire);
    }

    std::vector<std::uint32_t> parent_;
};

} // namespace coalesce::algorithms
