#include "algorithms/SpectralTrackOrder.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace coalesce::algorithms {

namespace {

constexpr std::uint32_t kNone = UINT32_MAX;
// Levels at most this big are solved exactly (a dense eigenproblem).
constexpr std::size_t kCoarsestSize = 100;
// Smoothing steps per level: enough to iron out what the coarser level could not resolve.
constexpr int kSmoothingSteps = 40;
// A stretch of time whose mean is held at zero holds at least this many tracks, so that small
// groups are only centred.
constexpr std::size_t kTracksPerTimeBin = 8;

using Entry = std::pair<std::uint32_t, double>; // (node or bin, weight)

// Compressed rows of (index, weight) entries, one row per node.
class SparseRows {
public:
    std::size_t size() const { return offsets_.size() - 1; }
    std::span<const Entry> row(std::uint32_t v) const {
        return std::span(entries_).subspan(offsets_[v], offsets_[v + 1] - offsets_[v]);
    }
    void addRow(std::span<const Entry> row) {
        entries_.insert(entries_.end(), row.begin(), row.end());
        offsets_.push_back(entries_.size());
    }

private:
    std::vector<std::size_t> offsets_{0};
    std::vector<Entry> entries_;
};

// One level of the multilevel solve: the graph (rows of neighbours, no self loops) and the
// constraints (rows of time bins): the mean over bin b, weighted by shares[v][b], must be zero.
struct Level {
    SparseRows graph;
    SparseRows shares;
    std::size_t bins = 1;
    std::vector<double> degree;

    void measure() {
        degree.assign(graph.size(), 0.0);
        for (std::uint32_t v = 0; v < graph.size(); ++v)
            for (const auto& [u, w] : graph.row(v))
                degree[v] += w;
    }
};

// Sums the entries of `rows` with one index; `rows` is reused.
void mergeByIndex(std::vector<Entry>& rows) {
    std::ranges::sort(rows, {}, &Entry::first);
    std::size_t kept = 0;
    for (const Entry& entry : rows) {
        if (kept > 0 && rows[kept - 1].first == entry.first)
            rows[kept - 1].second += entry.second;
        else
            rows[kept++] = entry;
    }
    rows.resize(kept);
}

// Merges each node with its most strongly joined free neighbour, or into that neighbour's
// group when all are taken, so every group of a connected graph holds at least two nodes and
// each level at most halves the size. Returns the group of each node; `groups` their number.
std::vector<std::uint32_t> aggregate(const SparseRows& graph, std::uint32_t& groups) {
    std::vector<std::uint32_t> group(graph.size(), kNone);
    groups = 0;
    for (std::uint32_t v = 0; v < graph.size(); ++v) {
        if (group[v] != kNone)
            continue;
        std::uint32_t free = kNone, any = kNone;
        double freeWeight = 0.0, anyWeight = 0.0;
        for (const auto& [u, w] : graph.row(v)) {
            if (group[u] == kNone && w > freeWeight) {
                free = u;
                freeWeight = w;
            }
            if (w > anyWeight) {
                any = u;
                anyWeight = w;
            }
        }
        if (free != kNone)
            group[v] = group[free] = groups++;
        else if (any != kNone)
            group[v] = group[any];
        else
            group[v] = groups++;
    }
    return group;
}

Level coarsen(const Level& fine, std::span<const std::uint32_t> group, std::uint32_t groups) {
    std::vector<std::vector<std::uint32_t>> members(groups);
    for (std::uint32_t v = 0; v < fine.graph.size(); ++v)
        members[group[v]].push_back(v);
    Level coarse;
    coarse.bins = fine.bins;
    std::vector<Entry> edges, shares;
    for (std::uint32_t g = 0; g < groups; ++g) {
        edges.clear();
        shares.clear();
        for (const std::uint32_t v : members[g]) {
            for (const auto& [u, w] : fine.graph.row(v))
                if (group[u] != g)
                    edges.emplace_back(group[u], w);
            const auto own = fine.shares.row(v);
            shares.insert(shares.end(), own.begin(), own.end());
        }
        mergeByIndex(edges);
        mergeByIndex(shares);
        coarse.graph.addRow(edges);
        coarse.shares.addRow(shares);
    }
    coarse.measure();
    return coarse;
}

// Removes from x what breaks the constraints, in the degree-weighted sense:
// x <- x - D^-1 C (C^T D^-1 C)^-1 C^T x, C the shares (nodes x bins).
class ZeroMeans {
public:
    explicit ZeroMeans(const Level& level) : level_(level) {
        Eigen::MatrixXd gram =
            Eigen::MatrixXd::Zero(Eigen::Index(level.bins), Eigen::Index(level.bins));
        for (std::uint32_t v = 0; v < level.graph.size(); ++v)
            for (const auto& [a, wa] : level.shares.row(v))
                for (const auto& [b, wb] : level.shares.row(v))
                    gram(a, b) += wa * wb / level.degree[v];
        // Bins no node of this group covers make the matrix singular; a ridge leaves their
        // (zero) mean alone.
        const double ridge = 1e-12 * std::max(gram.diagonal().maxCoeff(), 1.0);
        gram.diagonal().array() += ridge;
        gram_.compute(gram);
    }

    void apply(std::vector<double>& x) const {
        Eigen::VectorXd sums = Eigen::VectorXd::Zero(Eigen::Index(level_.bins));
        for (std::uint32_t v = 0; v < x.size(); ++v)
            for (const auto& [b, w] : level_.shares.row(v))
                sums(b) += w * x[v];
        const Eigen::VectorXd z = gram_.solve(sums);
        for (std::uint32_t v = 0; v < x.size(); ++v) {
            double correction = 0.0;
            for (const auto& [b, w] : level_.shares.row(v))
                correction += w * z(b);
            x[v] -= correction / level_.degree[v];
        }
    }

private:
    const Level& level_;
    Eigen::LDLT<Eigen::MatrixXd> gram_;
};

// Scales x to unit degree-weighted norm; false when it is zero.
bool normalise(const Level& level, std::vector<double>& x) {
    double norm = 0.0;
    for (std::size_t v = 0; v < x.size(); ++v)
        norm += level.degree[v] * x[v] * x[v];
    if (!(norm > 0.0) || !std::isfinite(norm))
        return false;
    const double scale = 1.0 / std::sqrt(norm);
    for (double& value : x)
        value *= scale;
    return true;
}

// The smallest solution of L x = lambda D x with C^T x = 0, for a small connected level: in
// y = D^1/2 x the constraints are orthogonality to D^-1/2 C, so the problem is the symmetric
// Laplacian restricted to the orthogonal complement of those columns.
std::vector<double> solveExactly(const Level& level) {
    const auto n = Eigen::Index(level.graph.size());
    Eigen::VectorXd rootInverse(n);
    for (Eigen::Index v = 0; v < n; ++v)
        rootInverse(v) = 1.0 / std::sqrt(level.degree[std::size_t(v)]);
    Eigen::MatrixXd laplacian = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXd constraints = Eigen::MatrixXd::Zero(n, Eigen::Index(level.bins));
    for (Eigen::Index v = 0; v < n; ++v) {
        laplacian(v, v) = 1.0;
        for (const auto& [u, w] : level.graph.row(std::uint32_t(v)))
            laplacian(v, u) -= w * rootInverse(v) * rootInverse(u);
        for (const auto& [b, w] : level.shares.row(std::uint32_t(v)))
            constraints(v, b) = w * rootInverse(v);
    }
    const Eigen::FullPivHouseholderQR<Eigen::MatrixXd> qr(constraints);
    const Eigen::Index free = n - qr.rank();
    if (free < 1)
        return std::vector<double>(level.graph.size(), 0.0);
    const Eigen::MatrixXd q = qr.matrixQ();
    const Eigen::MatrixXd complement = q.rightCols(free);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(complement.transpose() * laplacian *
                                                                complement);
    const Eigen::VectorXd y = complement * solver.eigenvectors().col(0);
    std::vector<double> x(level.graph.size());
    for (Eigen::Index v = 0; v < n; ++v)
        x[std::size_t(v)] = std::isfinite(y(v)) ? y(v) * rootInverse(v) : 0.0;
    return x;
}

// Lazy random-walk steps, each followed by restoring the constraints and rescaling: a power
// iteration that keeps the smoothest shape of x that the constraints allow.
void smooth(const Level& level, std::vector<double>& x) {
    const ZeroMeans zeroMeans(level);
    std::vector<double> next(x.size());
    for (int step = 0; step < kSmoothingSteps; ++step) {
        for (std::uint32_t v = 0; v < level.graph.size(); ++v) {
            double sum = 0.0;
            for (const auto& [u, w] : level.graph.row(v))
                sum += w * x[u];
            next[v] = 0.5 * (x[v] + sum / level.degree[v]);
        }
        zeroMeans.apply(next);
        if (!normalise(level, next))
            return;
        x.swap(next);
    }
}

std::vector<double> fiedlerVector(const Level& level, const model::ProgressToken& cancellation) {
    cancellation.throwIfCancelled();
    if (level.graph.size() <= kCoarsestSize)
        return solveExactly(level);
    std::uint32_t groups = 0;
    const std::vector<std::uint32_t> group = aggregate(level.graph, groups);
    const std::vector<double> coarse = fiedlerVector(coarsen(level, group, groups), cancellation);
    std::vector<double> x(level.graph.size());
    for (std::uint32_t v = 0; v < level.graph.size(); ++v)
        x[v] = coarse[group[v]];
    smooth(level, x);
    return x;
}

// The finest level of one connected group: its exchanges, and each track's degree shared out
// over the time bins of the group's span by the frames it lives in each.
Level finestLevel(const model::ClusterTracks& tracks, const TrackExchanges& exchanges,
                  std::span<const std::uint32_t> component, std::span<const std::uint32_t> local,
                  std::size_t timeBins) {
    Level level;
    std::size_t first = SIZE_MAX, end = 0;
    for (const std::uint32_t t : component) {
        first = std::min(first, tracks.track(t).firstFrame);
        end = std::max(end, tracks.track(t).lastFrame() + 1);
    }
    const std::size_t span = end - first;
    level.bins = std::clamp<std::size_t>(component.size() / kTracksPerTimeBin, 1,
                                         std::max<std::size_t>(std::min(timeBins, span), 1));
    std::vector<Entry> row;
    for (const std::uint32_t t : component) {
        row.clear();
        for (const TrackExchanges::Partner& p : exchanges.partners(t))
            if (local[p.track] != kNone)
                row.emplace_back(local[p.track], p.molecules);
        level.graph.addRow(row);
    }
    level.measure();
    for (std::uint32_t v = 0; v < component.size(); ++v) {
        const model::ClusterTrack track = tracks.track(component[v]);
        row.clear();
        const double share = level.degree[v] / double(track.sizes.size());
        for (std::size_t f = track.firstFrame; f <= track.lastFrame(); ++f)
            row.emplace_back(std::uint32_t((f - first) * level.bins / span), share);
        mergeByIndex(row);
        level.shares.addRow(row);
    }
    return level;
}

} // namespace

std::vector<std::uint32_t> spectralTrackOrder(const model::ClusterTracks& tracks,
                                              const TrackExchanges& exchanges,
                                              std::span<const std::uint32_t> ids,
                                              std::size_t timeBins,
                                              const model::ProgressToken& cancellation) {
    // Connected groups of exchanging tracks, found breadth first in the order given; `local`
    // numbers the tracks of the group being ordered.
    constexpr std::uint32_t kOutside = kNone - 1;
    std::vector<std::uint32_t> local(exchanges.trackCount(), kNone);
    for (const std::uint32_t t : ids)
        local[t] = kOutside;
    std::vector<std::vector<std::uint32_t>> components;
    std::vector<std::uint32_t> alone;
    for (const std::uint32_t start : ids) {
        if (local[start] != kOutside)
            continue;
        std::vector<std::uint32_t> component{start};
        local[start] = 0;
        for (std::size_t i = 0; i < component.size(); ++i)
            for (const TrackExchanges::Partner& p : exchanges.partners(component[i]))
                if (local[p.track] == kOutside) {
                    local[p.track] = std::uint32_t(component.size());
                    component.push_back(p.track);
                }
        if (component.size() == 1)
            alone.push_back(start);
        else
            components.push_back(std::move(component));
    }
    std::ranges::stable_sort(components, std::greater{}, &std::vector<std::uint32_t>::size);

    std::vector<std::uint32_t> order;
    order.reserve(ids.size());
    for (const std::vector<std::uint32_t>& component : components) {
        const std::vector<double> x =
            fiedlerVector(finestLevel(tracks, exchanges, component, local, timeBins), cancellation);
        std::vector<std::uint32_t> byPlace(component.size());
        std::iota(byPlace.begin(), byPlace.end(), 0u);
        std::ranges::sort(byPlace, [&](std::uint32_t a, std::uint32_t b) {
            return x[a] != x[b] ? x[a] < x[b] : component[a] < component[b];
        });
        for (const std::uint32_t i : byPlace)
            order.push_back(component[i]);
    }
    order.insert(order.end(), alone.begin(), alone.end());
    return order;
}

} // namespace coalesce::algorithms
