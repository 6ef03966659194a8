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

// For each clustered particle (index into Membership::members), the neighbour pairs that link
// it within its cluster, as CSR into `pairs`.
struct Links {
    std::vector<NeighbourPair> pairs; // i, j index Membership::members
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> pairOf;
};

Links linksWithinClusters(const model::ParticleFrame& frame, const model::ClusterLabels& labels,
                          const Membership& membership, double linkCutoff,
                          const std::string& source) {
    std::vector<glm::dvec3> positions;
    positions.reserve(membership.members.size());
    for (const std::uint32_t particle : membership.members)
        positions.push_back(frame.positions[particle]);
    Links links;
    links.start.assign(positions.size() + 1, 0);
    if (positions.empty())
        return links;
    const NeighbourGrid grid(frame.box, positions, linkCutoff, source);
    links.pairs = grid.pairs();
    std::erase_if(links.pairs, [&](const NeighbourPair& pair) {
        return labels.label(membership.members[pair.i]) != labels.label(membership.members[pair.j]);
    });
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

model::ClusterEllipsoid principalEllipsoid(const glm::dvec3& centre, const glm::dmat3& gyration) {
    Eigen::Matrix3d tensor;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            tensor(r, c) = gyration[c][r];
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(tensor);
    model::ClusterEllipsoid ellipsoid;
    ellipsoid.centre = centre;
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
    const Links links = linksWithinClusters(frame, labels, membership, linkCutoff, source);

    // Offsets of the unwrapped members from their cluster's first member, by member slot.
    std::vector<glm::dvec3> offset(membership.members.size());
    std::vector<bool> placed(membership.members.size(), false);
    std::vector<std::uint32_t> toVisit;
    std::vector<model::ClusterRecord> records;
    records.reserve(labels.clusterCount());
    for (std::uint32_t k = 0; k < labels.clusterCount(); ++k) {
        const std::uint32_t first = membership.start[k];
        const std::uint32_t end = membership.start[k + 1];
        const glm::dvec3 origin = frame.positions[membership.members[first]];
        auto massOf = [&](std::uint32_t slot) {
            return masses[frame.typeIndices[membership.members[slot]]];
        };
        double mass = 0.0;
        glm::dvec3 moment{0.0};
        for (std::uint32_t seed = first; seed < end; ++seed) {
            if (placed[seed])
                continue;
            const glm::dvec3 centreSoFar = mass > 0.0 ? moment / mass : glm::dvec3{0.0};
            offset[seed] =
                centreSoFar + frame.box.minimumImage(frame.positions[membership.members[seed]] -
                                                     origin - centreSoFar);
            placed[seed] = true;
            toVisit.assign(1, seed);
            while (!toVisit.empty()) {
                const std::uint32_t slot = toVisit.back();
                toVisit.pop_back();
                mass += massOf(slot);
                moment += massOf(slot) * offset[slot];
                for (std::uint32_t l = links.start[slot]; l < links.start[slot + 1]; ++l) {
                    const NeighbourPair& pair = links.pairs[links.pairOf[l]];
                    const bool forward = pair.i == slot;
                    const std::uint32_t other = forward ? pair.j : pair.i;
                    if (placed[other])
                        continue;
                    offset[other] = offset[slot] + (forward ? pair.delta : -pair.delta);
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
        record.gyration = gyration;
        record.radiusOfGyration = std::sqrt(gyration[0][0] + gyration[1][1] + gyration[2][2]);
        record.ellipsoid = principalEllipsoid(record.centre, gyration);
        records.push_back(record);
    }
    return model::ClusterProperties(std::move(records), source);
}

} // namespace coalesce::algorithms
