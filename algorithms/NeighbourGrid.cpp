#include "algorithms/NeighbourGrid.h"

#include "model/data/Error.h"
#include "model/data/HugePages.h"
#include "model/data/Slices.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

namespace coalesce::algorithms {

namespace {

// Below this many particles a second thread costs more than it saves.
constexpr std::size_t kParallelThreshold = 20000;
// Pairs handed to a visitor at a time: large enough to make the call cost vanish, small
// enough to stay in the L1/L2 cache.
constexpr std::size_t kBatchSize = 1024;
// Cells per axis; x_ numbers them in 16 bits.
constexpr int kMaxCellsPerAxis = 1024;

std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

unsigned automaticThreads(std::size_t particles) {
    return particles < kParallelThreshold ? 1 : model::usableCores();
}

} // namespace

NeighbourGrid::NeighbourGrid(const model::Box& box, std::span<const glm::dvec3> positions,
                             double cutoff, const std::string& source)
    : positions_(positions), cutoff_(cutoff), cutoff2_(cutoff * cutoff), box_(box),
      orthogonal_(!box.isTriclinic()), periodic_(box.periodicity()) {
    if (!(cutoff > 0.0) || !std::isfinite(cutoff))
        throw model::Error("neighbour cut-off must be a positive number, got " + number(cutoff),
                           model::ErrorContext::inFile(source, "cutoff", number(cutoff)));
    if (positions.size() >= std::numeric_limits<std::uint32_t>::max())
        throw model::Error("too many particles for the neighbour grid",
                           model::ErrorContext::inFile(source));
    glm::dvec3 origin(0.0), heights(1.0);
    glm::dmat3 inverse(1.0);
    if (box.isEmpty()) {
        if (periodic_[0] || periodic_[1] || periodic_[2])
            throw model::Error("a periodic box with zero volume has no minimum image",
                               model::ErrorContext::inFile(source, "box"));
    } else {
        origin = box.origin();
        // The same inverse as Box's, so that the orthogonal minimum image below rounds alike.
        inverse = glm::inverse(box.cell());
        heights = box.heights();
        for (int a = 0; a < 3; ++a) {
            length_[a] = box.cell()[a][a];
            inverseLength_[a] = inverse[a][a];
        }
    }
    for (int a = 0; a < 3; ++a)
        if (periodic_[a] && cutoff > 0.5 * heights[a])
            throw model::Error("neighbour cut-off " + number(cutoff) +
                                   " exceeds half the periodic box height " + number(heights[a]) +
                                   " along axis " + "xyz"[a] +
                                   "; use a larger box or a smaller cut-off",
                               model::ErrorContext::inFile(source, "cutoff", number(cutoff)));

    const std::size_t n = positions.size();
    // Non-periodic axes span the particles' own range, found in a first pass.
    glm::dvec3 low(0.0), high(1.0);
    for (int a = 0; a < 3; ++a)
        if (!periodic_[a]) {
            low[a] = std::numeric_limits<double>::max();
            high[a] = std::numeric_limits<double>::lowest();
        }
    const bool open = !periodic_[0] || !periodic_[1] || !periodic_[2];
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3& p = positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw model::Error("particle " + std::to_string(i) + " has a non-finite position",
                               model::ErrorContext::inFile(source, "position"));
        if (open) {
            const glm::dvec3 f = inverse * (p - origin);
            for (int a = 0; a < 3; ++a)
                if (!periodic_[a]) {
                    low[a] = std::min(low[a], f[a]);
                    high[a] = std::max(high[a], f[a]);
                }
        }
    }
    glm::dvec3 extent(1.0);
    for (int a = 0; a < 3; ++a) {
        if (!periodic_[a])
            extent[a] = n == 0 ? 0.0 : high[a] - low[a];
        // A cell at least one cut-off wide (perpendicular to its faces) keeps every pair
        // within the 27 neighbouring cells.
        const double count = std::floor(extent[a] * heights[a] / cutoff);
        cells_[a] = static_cast<int>(std::clamp(count, 1.0, double(kMaxCellsPerAxis)));
    }
    // Memory goes per row of cells (along x): sparse (vapour-like) or huge sets would
    // waste it on empty rows. Merging rows keeps the search correct, only less selective.
    const std::size_t maxRows = 4 * n + 64;
    while (std::size_t(cells_.y) * cells_.z > maxRows) {
        int& larger = cells_[cells_.y >= cells_.z ? 1 : 2];
        larger = std::max(1, larger / 2);
    }
    // Two cells on a periodic axis are each other's neighbour on both sides: one cell there
    // lets the search name every neighbouring cell once.
    for (int a = 0; a < 3; ++a)
        if (periodic_[a] && cells_[a] == 2)
            cells_[a] = 1;
    // Of two opposite neighbouring rows only the one ahead in (z, y) is searched, so that
    // each pair of cells is searched once. An axis with one cell has no neighbours along it.
    for (int dz = 0; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            if ((dz > 0 || dy > 0) && (dy == 0 || cells_.y > 1) && (dz == 0 || cells_.z > 1))
                rowOffsets_.push_back({dy, dz});

    // Cell of every particle: its row (y, z) and its place x along the row.
    glm::dvec3 scale(0.0);
    for (int a = 0; a < 3; ++a)
        if (extent[a] > 0.0)
            scale[a] = cells_[a] / extent[a];
    const std::size_t rowCount = std::size_t(cells_.y) * cells_.z;
    std::vector<std::uint32_t> rowOf;
    std::vector<std::uint16_t> xOf;
    model::resizeWithHugePages(rowOf, n);
    model::resizeWithHugePages(xOf, n);
    const unsigned workers = automaticThreads(n);
    model::inSlices(n, workers, [&](std::size_t first, std::size_t end, unsigned) {
        for (std::size_t i = first; i < end; ++i) {
            glm::dvec3 f = inverse * (positions[i] - origin);
            glm::ivec3 c;
            for (int a = 0; a < 3; ++a) {
                // Points slightly outside the box (LAMMPS wraps only when re-neighbouring)
                // land in the cell of their periodic image.
                if (periodic_[a] && !(f[a] >= 0.0 && f[a] < 1.0)) {
                    f[a] -= std::floor(f[a]);
                    if (f[a] >= 1.0)
                        f[a] = 0.0;
                }
                c[a] = std::clamp(static_cast<int>((f[a] - low[a]) * scale[a]), 0, cells_[a] - 1);
            }
            rowOf[i] = static_cast<std::uint32_t>(std::size_t(c.z) * cells_.y + c.y);
            xOf[i] = static_cast<std::uint16_t>(c.x);
        }
    });

    // Two stable counting sorts (by x, then by row) order the particles by cell, each cell
    // in particle order. Their tables are small enough for the cache, where one counting
    // sort over all cells would miss it on nearly every particle; and no array over all
    // cells is needed, which sparse (vapour-like) sets would mostly leave empty.
    std::vector<std::uint32_t> byX;
    model::resizeWithHugePages(byX, n);
    {
        std::vector<std::uint32_t> start(std::size_t(cells_.x) + 1, 0);
        for (std::size_t i = 0; i < n; ++i)
            ++start[xOf[i] + 1];
        for (int x = 0; x < cells_.x; ++x)
            start[x + 1] += start[x];
        for (std::size_t i = 0; i < n; ++i)
            byX[start[xOf[i]]++] = static_cast<std::uint32_t>(i);
    }
    rowStart_.assign(rowCount + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        ++rowStart_[rowOf[i] + 1];
    for (std::size_t r = 0; r < rowCount; ++r)
        rowStart_[r + 1] += rowStart_[r];
    model::resizeWithHugePages(particles_, n);
    {
        std::vector<std::uint32_t> next(rowStart_.begin(), rowStart_.end() - 1);
        for (const std::uint32_t i : byX)
            particles_[next[rowOf[i]]++] = i;
    }
    model::resizeWithHugePages(sorted_, n);
    model::resizeWithHugePages(x_, n);
    model::inSlices(n, workers, [&](std::size_t first, std::size_t end, unsigned) {
        for (std::size_t k = first; k < end; ++k) {
            sorted_[k] = positions[particles_[k]];
            x_[k] = xOf[particles_[k]];
        }
    });
}

unsigned NeighbourGrid::threadCount(unsigned requested) const {
    const unsigned wanted = requested != 0 ? requested : automaticThreads(positions_.size());
    const std::size_t rowCount = rowStart_.size() - 1;
    return static_cast<unsigned>(std::clamp<std::size_t>(wanted, 1, rowCount));
}

template <bool Orthogonal>
void NeighbourGrid::visitRows(std::size_t firstRow, std::size_t endRow, unsigned thread,
                              const PairVisitor& visit) const {
    std::vector<NeighbourPair> batch;
    batch.reserve(kBatchSize);
    // Locals, so that the compiler need not reload them after every write to the batch.
    const std::array<bool, 3> periodic = periodic_;
    const glm::dvec3 length = length_, inverseLength = inverseLength_;
    const double cutoff2 = cutoff2_;
    const glm::dvec3* const sorted = sorted_.data();
    const auto test = [&](std::uint32_t a, const glm::dvec3& position, std::uint32_t b) {
        glm::dvec3 delta = sorted[b] - position;
        if constexpr (Orthogonal) {
            // Box::minimumImage without its zero off-diagonal terms: the same roundings. A
            // fraction within ±0.5 rounds to 0 (ties to even), which skips most nearbyint calls.
            for (int k = 0; k < 3; ++k)
                if (periodic[k]) {
                    const double f = delta[k] * inverseLength[k];
                    if (std::abs(f) > 0.5)
                        delta[k] -= length[k] * std::nearbyint(f);
                }
        } else {
            delta = box_.minimumImage(delta);
        }
        const double r2 = glm::dot(delta, delta);
        if (!(r2 < cutoff2))
            return;
        // The difference is taken from the lower particle index, as i < j promises; negating
        // it is exact, as is the minimum image of a negated vector.
        const std::uint32_t p = particles_[a], q = particles_[b];
        if (p < q)
            batch.push_back({p, q, r2, delta});
        else
            batch.push_back({q, p, r2, -delta});
        if (batch.size() == kBatchSize) {
            visit(thread, batch);
            batch.clear();
        }
    };
    const auto testAll = [&](std::uint32_t a, std::uint32_t begin, std::uint32_t end) {
        const glm::dvec3 position = sorted[a];
        for (std::uint32_t b = begin; b < end; ++b)
            test(a, position, b);
    };
    const std::uint16_t* const x = x_.data();
    const int nx = cells_.x;
    // A periodic row of three or more cells also joins its last and its first cell.
    const bool wraps = periodic[0] && nx > 2;
    const std::uint16_t last = static_cast<std::uint16_t>(nx - 1);
    const auto firstOf = [&](std::uint32_t from, std::uint32_t to, int cell) {
        return std::uint32_t(std::lower_bound(x + from, x + to, cell) - x);
    };
    for (std::size_t row = firstRow; row < endRow; ++row) {
        const std::uint32_t begin = rowStart_[row], end = rowStart_[row + 1];
        if (begin == end)
            continue;
        // Along its own row a particle pairs with those after it in its cell and the next.
        for (std::uint32_t a = begin; a < end; ++a) {
            std::uint32_t stop = a + 1;
            while (stop < end && x[stop] <= x[a] + 1)
                ++stop;
            testAll(a, a + 1, stop);
        }
        if (wraps && x[end - 1] == last && x[begin] == 0) {
            const std::uint32_t headEnd = firstOf(begin, end, 1);
            for (std::uint32_t a = firstOf(begin, end, last); a < end; ++a)
                testAll(a, begin, headEnd);
        }
        const int cy = int(row % cells_.y), cz = int(row / cells_.y);
        for (const glm::ivec2& offset : rowOffsets_) {
            int y = cy + offset.x, z = cz + offset.y;
            if (y < 0 || y >= cells_.y) {
                if (!periodic[1])
                    continue;
                y = y < 0 ? y + cells_.y : y - cells_.y;
            }
            if (z >= cells_.z) {
                if (!periodic[2])
                    continue;
                z -= cells_.z;
            }
            const std::size_t other = std::size_t(z) * cells_.y + std::size_t(y);
            const std::uint32_t otherBegin = rowStart_[other], otherEnd = rowStart_[other + 1];
            if (otherBegin == otherEnd)
                continue;
            // Cells x - 1 .. x + 1 of the other row: a window sliding along it.
            std::uint32_t from = otherBegin, to = otherBegin;
            for (std::uint32_t a = begin; a < end; ++a) {
                while (from < otherEnd && x[from] + 1 < x[a])
                    ++from;
                to = std::max(to, from);
                while (to < otherEnd && x[to] <= x[a] + 1)
                    ++to;
                testAll(a, from, to);
            }
            if (wraps) {
                // Particles in the first cell meet the other row's last cell, and back.
                if (x[begin] == 0 && x[otherEnd - 1] == last) {
                    const std::uint32_t tail = firstOf(otherBegin, otherEnd, last);
                    for (std::uint32_t a = begin; a < end && x[a] == 0; ++a)
                        testAll(a, tail, otherEnd);
                }
                if (x[end - 1] == last && x[otherBegin] == 0) {
                    const std::uint32_t headEnd = firstOf(otherBegin, otherEnd, 1);
                    for (std::uint32_t a = firstOf(begin, end, last); a < end; ++a)
                        testAll(a, otherBegin, headEnd);
                }
            }
        }
    }
    if (!batch.empty())
        visit(thread, batch);
}

void NeighbourGrid::forEachPair(const PairVisitor& visit, unsigned requestedThreads) const {
    const std::size_t rowCount = rowStart_.size() - 1;
    const unsigned threads = threadCount(requestedThreads);
    // Split by particle count so that threads get similar work.
    std::vector<std::size_t> bounds(threads + 1, rowCount);
    for (std::size_t t = 0, r = 0; t < threads; ++t) {
        bounds[t] = r;
        const std::size_t target = positions_.size() * (t + 1) / threads;
        while (r < rowCount && rowStart_[r + 1] <= target)
            ++r;
    }
    const auto work = [&](unsigned t) {
        if (orthogonal_)
            visitRows<true>(bounds[t], bounds[t + 1], t, visit);
        else
            visitRows<false>(bounds[t], bounds[t + 1], t, visit);
    };
    std::vector<std::jthread> workers;
    for (unsigned t = 1; t < threads; ++t)
        workers.emplace_back(work, t);
    work(0);
}

std::vector<NeighbourPair> NeighbourGrid::pairs(unsigned requestedThreads) const {
    const unsigned threads = threadCount(requestedThreads);
    std::vector<std::vector<NeighbourPair>> parts(threads);
    forEachPair(
        [&](unsigned thread, std::span<const NeighbourPair> batch) {
            parts[thread].insert(parts[thread].end(), batch.begin(), batch.end());
        },
        threads);
    if (threads == 1)
        return std::move(parts[0]);
    std::size_t total = 0;
    for (const auto& part : parts)
        total += part.size();
    std::vector<NeighbourPair> out;
    out.reserve(total);
    // Workers own consecutive cell ranges, so their lists in turn give the serial order.
    for (const auto& part : parts)
        out.insert(out.end(), part.begin(), part.end());
    return out;
}

void forEachNeighbourPair(const model::ParticleFrame& frame, double cutoff,
                          model::ProgressToken& progress, const std::string& source,
                          const NeighbourGrid::PairVisitor& visit) {
    NeighbourGrid(frame.box, frame.positions, cutoff, source).forEachPair(visit);
    progress.throwIfCancelled();
}

} // namespace coalesce::algorithms
