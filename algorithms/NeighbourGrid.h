#pragma once
// Cell-list neighbour search: every pair i < j closer than the cut-off (strictly), once,
// with r² and the minimum-image vector, in double precision. Works for orthogonal and
// triclinic, fully, partly or non-periodic boxes and for points slightly outside the box.
// Immutable after construction; searches may run from several threads at once. The grid
// keeps a view of the positions: they must outlive it.

#include "model/data/Box.h"
#include "model/data/ParticleFrame.h"
#include "model/data/ProgressToken.h"

#include <array>
#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

namespace coalesce::algorithms {

struct NeighbourPair {
    std::uint32_t i = 0;
    std::uint32_t j = 0; // i < j
    double r2 = 0.0;     // |delta|²
    glm::dvec3 delta{0}; // minimum image of position j - position i
};

class NeighbourGrid {
public:
    // Receives the pairs found by worker `thread` (0 .. threads - 1) in batches. Calls with
    // one thread index come one after another; calls with different indices run concurrently.
    // It must not throw (a worker thread has no one to hand the exception to).
    using PairVisitor = std::function<void(unsigned thread, std::span<const NeighbourPair> batch)>;

    // Throws Error (naming `source`) when the cut-off is not positive, exceeds half the
    // shortest periodic box height, or a position is not finite.
    NeighbourGrid(const model::Box& box, std::span<const glm::dvec3> positions, double cutoff,
                  const std::string& source);

    double cutoff() const { return cutoff_; }
    // How many workers a search asked for `requested` threads uses: 0 picks one per core this
    // process may run on (its CPU affinity) for large sets, one for small ones.
    unsigned threadCount(unsigned requested = 0) const;

    // Hands every pair to `visit` exactly once without collecting them; the cheap way to
    // consume pairs. Each worker sees its pairs in the order pairs() lists them.
    void forEachPair(const PairVisitor& visit, unsigned threads = 0) const;

    // All pairs, in a deterministic order (by cell, then by particle within the cell)
    // independent of the number of threads.
    std::vector<NeighbourPair> pairs(unsigned threads = 0) const;

private:
    template <bool Orthogonal>
    void visitRows(std::size_t firstRow, std::size_t endRow, unsigned thread,
                   const PairVisitor& visit) const;

    std::span<const glm::dvec3> positions_;
    double cutoff_ = 0.0;
    double cutoff2_ = 0.0;
    model::Box box_;
    // Orthogonal boxes take a cheaper minimum image, computed exactly as Box does.
    bool orthogonal_ = true;
    glm::dvec3 length_{0.0};        // cell diagonal (orthogonal boxes)
    glm::dvec3 inverseLength_{0.0}; // diagonal of the inverse cell (orthogonal boxes)
    std::array<bool, 3> periodic_{false, false, false};
    glm::ivec3 cells_{1};
    // (dy, dz) of the neighbouring rows of cells that a row pairs with.
    std::vector<glm::ivec2> rowOffsets_;
    // Particles ordered by cell: by row (y, z), along the row by x, then by index. Row r
    // (y + z * cells_.y) holds entries rowStart_[r] .. rowStart_[r + 1].
    std::vector<std::uint32_t> rowStart_;
    std::vector<std::uint32_t> particles_; // particle index of each entry
    std::vector<glm::dvec3> sorted_;       // its position, for locality
    std::vector<std::uint16_t> x_;         // its cell along the row
};

// Every pair of the frame's particles closer than `cutoff`, handed to `visit` (the criteria's
// common first step); checks for cancellation once the search is done.
void forEachNeighbourPair(const model::ParticleFrame& frame, double cutoff,
                          model::ProgressToken& progress, const std::string& source,
                          const NeighbourGrid::PairVisitor& visit);

} // namespace coalesce::algorithms
