#include "algorithms/ClusterPropertiesCalculator.h"

#include "algorithms/NeighbourGrid.h"
#include "model/data/Error.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace coalesce::algorithms {

namespace {

// The members of cluster k (1-based) are members[start[k - 1] .. start[k]), in frame order.
struct Membership {
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> members;
};

Membership membersByCluster(const model::ClusterLabels& labels) {
    Membership result;
    result.start.assign(labels.clusterCount() + 1, 0);
    for (std::size_t k = 0; k < labels.clusterCount(); ++k)
        result.start[k + 1] = result.start[k] + labels.sizes()[k];
    result.members.resize(result.start.back());
    std::vector<std::uint32_t> next(result.start.begin(), result.start.end() - 1);
    for (std::size_t i = 0; i < labels.particleCount(); ++i) {
        if (const std::uint32_t label = labels.label(i); label != 0)
            result.members[next[label - 1]++] = static_cast<std::uint32_t>(i);
    }
    return result;
}

// The neighbour pairs that link members of the same cluster, among the member slots `slots`
// (indices into Membership::members); pairs and the CSR index refer to positions in `slots`.
struct Links {
    std::vector<NeighbourPair> pairs;
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> pairOf;
};

Links linksWithinClusters(const model::ParticleFrame& frame, const model::ClusterLabels& labels,
                          const Membership& membership, const std::vector<std::uint32_t>& slots,
                          double linkCutoff, const std::string& source) {
    std::vector<glm::dvec3> positions;
    positions.reserve(slots.size());
    for (const std::uint32_t slot : slots)
        positions.push_back(frame.positions[membership.members[slot]]);
    Links links;
    links.start.assign(positions.size() + 1, 0);
    if (positions.empty())
        return links;
    const NeighbourGrid grid(frame.box, positions, linkCutoff, source);
    links.pairs = grid.pairs();
    const auto labelOf = [&](std::uint32_t n) {
        return labels.label(membership.members[slots[n]]);
    };
    std::erase_if(links.pairs,
                  [&](const NeighbourPair& pair) { return labelOf(pair.i) != labelOf(pair.j); });
    for (const NeighbourPair& pair : links.pairs) {
        ++links.start[pair.i + 1];
        ++links.start[pair.j + 1];
    }
    for (std::size_t n = 0; n < positions.size(); ++n)
        links.start[n + 1] += links.start[n];
    links.pairOf.resize(links.start.back());
    std::vector<std::uint32_t> next(links.start.begin(), links.start.end() - 1);
    for (std::uint32_t p = 0; p < links.pairs.size(); ++p) {
        links.pairOf[next[links.pairs[p].i]++] = p;
        links.pairOf[next[links.pairs[p].j]++] = p;
    }
    return links;
}

// Places every member of cluster [first, end) by minimum image relative to the first member
// and says whether that is its unwrapping. It is when, along every periodic axis, the placed
// members span less than the box minus two link lengths (in fractional coordinates 1 - 2 s,
// s = link / height): a connected cluster with a member more than half a box from the first
// one has members on both sides of that half-way plane, which minimum image puts almost a
// box apart. Most clusters are far smaller than the box, so the walk is rarely needed.
bool placeByMinimumImage(const model::ParticleFrame& frame, const Membership& membership,
                         std::uint32_t first, std::uint32_t end, const glm::dmat3& inverseCell,
                         const glm::dvec3& linkFraction, std::vector<glm::dvec3>& offset) {
    const model::Box& box = frame.box;
    const glm::dvec3 origin = frame.positions[membership.members[first]];
    glm::dvec3 low(0.0), high(0.0);
    for (std::uint32_t slot = first; slot < end; ++slot) {
        offset[slot] = box.minimumImage(frame.positions[membership.members[slot]] - origin);
        const glm::dvec3 f = inverseCell * offset[slot];
        low = glm::min(low, f);
        high = glm::max(high, f);
    }
    for (int a = 0; a < 3; ++a)
        if (box.periodicity()[a] && high[a] - low[a] >= 1.0 - 2.0 * linkFraction[a])
            return false;
    return true;
}

model::ClusterEllipsoid principalEllipsoid(const glm::dmat3& gyration) {
    Eigen::Matrix3d tensor;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            tensor(r, c) = gyration[c][r];
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(tensor);
    model::ClusterEllipsoid ellipsoid;
    // Eigen sorts eigenvalues increasingly; the record lists the major axis first.
    for (int k = 0; k < 3; ++k) {
        const int source = 2 - k;
        // Rounding can make the eigenvalue of a flat or linear cluster slightly negative.
        ellipsoid.radii[k] = std::sqrt(5.0 * std::max(0.0, solver.eigenvalues()[source]));
        for (int r = 0; r < 3; ++r)
            ellipsoid.axes[k][r] = solver.eigenvectors()(r, source);
    }
    if (glm::determinant(ellipsoid.axes) < 0.0)
        ellipsoid.axes[2] = -ellipsoid.axes[2];
    return ellipsoid;
}

} // namespace

model::ClusterProperties ClusterPropertiesCalculator::compute(const model::ParticleFrame& frame,
                                                              const model::ParticleTypes& types,
                                                              const model::ClusterLabels& labels,
                                                              double linkCutoff,
                                                              const std::string& source) {
    if (labels.particleCount() != frame.size())
        throw model::Error("cluster labels are for a different frame",
                           model::ErrorContext::inFile(source, "particle count",
                                                       std::to_string(labels.particleCount()) +
                                                           " labels for " +
                                                           std::to_string(frame.size())));
    if (!std::isfinite(linkCutoff) || linkCutoff <= 0.0)
        throw model::Error(
            "link cut-off for unwrapping clusters must be positive",
            model::ErrorContext::inFile(source, "link cut-off", std::to_string(linkCutoff)));
    const std::vector<double> masses = types.massesOf(frame, source);
    const Membership membership = membersByCluster(labels);
    const auto massOf = [&](std::uint32_t slot) {
        return masses[frame.typeIndices[membership.members[slot]]];
    };

    // Offsets of the unwrapped members from their cluster's first member, by member slot.
    std::vector<glm::dvec3> offset(membership.members.size());
    const bool periodic = std::find(frame.box.periodicity().begin(), frame.box.periodicity().end(),
                                    true) != frame.box.periodicity().end();
    if (periodic && frame.box.isEmpty())
        throw model::Error("a periodic box with zero volume has no minimum image",
                           model::ErrorContext::inFile(source, "box"));
    const glm::dmat3 inverseCell = periodic ? glm::inverse(frame.box.cell()) : glm::dmat3(1.0);
    const glm::dvec3 linkFraction = periodic ? linkCutoff / frame.box.heights() : glm::dvec3(0.0);
    std::vector<bool> walked(labels.clusterCount(), false);
    std::vector<std::uint32_t> walkSlots;
    for (std::uint32_t k = 0; k < labels.clusterCount(); ++k) {
        const std::uint32_t first = membership.start[k], end = membership.start[k + 1];
        if (!placeByMinimumImage(frame, membership, first, end, inverseCell, linkFraction,
                                 offset)) {
            walked[k] = true;
            for (std::uint32_t slot = first; slot < end; ++slot)
                walkSlots.push_back(slot);
        }
    }
    // The clusters that may reach around the box are unwrapped by walking their links.
    const Links links =
        linksWithinClusters(frame, labels, membership, walkSlots, linkCutoff, source);
    std::vector<std::uint32_t> localOf(membership.members.size(), 0);
    for (std::uint32_t n = 0; n < walkSlots.size(); ++n)
        localOf[walkSlots[n]] = n;
    std::vector<bool> placed(walkSlots.size(), false);
    std::vector<std::uint32_t> toVisit;

    std::vector<model::ClusterRecord> records;
    records.reserve(labels.clusterCount());
    for (std::uint32_t k = 0; k < labels.clusterCount(); ++k) {
        const std::uint32_t first = membership.start[k];
        const std::uint32_t end = membership.start[k + 1];
        const glm::dvec3 origin = frame.positions[membership.members[first]];
        double mass = 0.0;
        glm::dvec3 moment{0.0};
        for (std::uint32_t seed = first; seed < end && !walked[k]; ++seed) {
            mass += massOf(seed);
            moment += massOf(seed) * offset[seed];
        }
        // Along which periodic axes a link closes a loop onto a member's own image: the
        // cluster is connected to its image (ARCHITECTURE.md §7). Only clusters minimum image
        // could not place may: the others span less than 1 - 2 s along every periodic axis.
        std::uint8_t spanningAxes = 0;
        for (std::uint32_t seed = first; seed < end && walked[k]; ++seed) {
            if (placed[localOf[seed]])
                continue;
            const glm::dvec3 centreSoFar = mass > 0.0 ? moment / mass : glm::dvec3{0.0};
            offset[seed] =
                centreSoFar + frame.box.minimumImage(frame.positions[membership.members[seed]] -
                                                     origin - centreSoFar);
            placed[localOf[seed]] = true;
            toVisit.assign(1, localOf[seed]);
            while (!toVisit.empty()) {
                const std::uint32_t local = toVisit.back();
                toVisit.pop_back();
                const std::uint32_t slot = walkSlots[local];
                mass += massOf(slot);
                moment += massOf(slot) * offset[slot];
                for (std::uint32_t l = links.start[local]; l < links.start[local + 1]; ++l) {
                    const NeighbourPair& pair = links.pairs[links.pairOf[l]];
                    const bool forward = pair.i == local;
                    const std::uint32_t other = forward ? pair.j : pair.i;
                    const glm::dvec3 reached = offset[slot] + (forward ? pair.delta : -pair.delta);
                    if (placed[other]) {
                        // Offsets differ by a lattice vector: whole cells along each axis.
                        const glm::dvec3 cells = inverseCell * (reached - offset[walkSlots[other]]);
                        for (int a = 0; a < 3; ++a)
                            if (frame.box.periodicity()[a] && std::abs(cells[a]) > 0.5)
                                spanningAxes |= std::uint8_t(1u << a);
                        continue;
                    }
                    offset[walkSlots[other]] = reached;
                    placed[other] = true;
                    toVisit.push_back(other);
                }
            }
        }
        const glm::dvec3 centre = moment / mass;
        glm::dmat3 gyration{0.0};
        for (std::uint32_t slot = first; slot < end; ++slot) {
            const glm::dvec3 d = offset[slot] - centre;
            gyration += massOf(slot) * glm::outerProduct(d, d);
        }
        gyration /= mass;

        model::ClusterRecord record;
        record.cluster = k + 1;
        record.size = end - first;
        record.mass = mass;
        record.centre = frame.box.wrap(origin + centre);
        record.radiusOfGyration = std::sqrt(gyration[0][0] + gyration[1][1] + gyration[2][2]);
        record.ellipsoid = principalEllipsoid(gyration);
        record.spanningAxes = spanningAxes;
        records.push_back(record);
    }
    return model::ClusterProperties(std::move(records), source);
}

} // namespace coalesce::algorithms
