#pragma once
// The geometry of every cluster of one frame (size, mass, centre of mass, gyration tensor,
// radius of gyration, PCA ellipsoid), one record per cluster number. Immutable value;
// thread-safe to share. Lengths in the trajectory's length unit, masses in its mass unit.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace coalesce::model {

// The ellipsoid of a cluster's principal components, centred on the cluster's centre of mass.
// radii[k] = sqrt(5 λ_k), λ_k the k-th eigenvalue of the mass-weighted gyration tensor: the
// points of a uniformly filled solid ellipsoid have second moment a²/5 along a semi-axis a, so
// this gives its semi-axes back.
struct ClusterEllipsoid {
    glm::dmat3 axes{1.0};  // orthonormal columns, right-handed, major axis first
    glm::dvec3 radii{0.0}; // semi-axis along each column of axes, decreasing
};

// One record per cluster and frame, ~10^6 per run: only what cannot be derived is stored.
struct ClusterRecord {
    std::uint32_t cluster = 0; // the cluster number of ClusterLabels (1..K)
    std::uint32_t size = 0;    // number of particles
    double mass = 0.0;
    // Centre of mass of the cluster unwrapped across periodic boundaries, then wrapped
    // into the box, so it lies among the members even when they straddle a box face.
    glm::dvec3 centre{0.0};
    double radiusOfGyration = 0.0; // sqrt(trace(gyration()))
    ClusterEllipsoid ellipsoid;
    // Bit a set: along periodic cell axis a the cluster is connected to its own image (a chain
    // of links within the criterion's link range leads from a member to its image shifted
    // along a), a finite-size warning (ARCHITECTURE.md §7).
    std::uint8_t spanningAxes = 0;

    bool spansBox() const { return spanningAxes != 0; }

    // Σ m (r - centre)(r - centre)ᵀ / Σ m over the unwrapped members, rebuilt from its
    // eigen-decomposition (the ellipsoid): Σ_k (radii[k]² / 5) axes[k] axes[k]ᵀ.
    glm::dmat3 gyration() const {
        glm::dmat3 tensor(0.0);
        for (int k = 0; k < 3; ++k)
            tensor += (ellipsoid.radii[k] * ellipsoid.radii[k] / 5.0) *
                      glm::outerProduct(ellipsoid.axes[k], ellipsoid.axes[k]);
        return tensor;
    }
};

class ClusterProperties {
public:
    ClusterProperties() = default;
    // `records[k - 1]` must describe cluster k; throws Error naming `source` otherwise.
    ClusterProperties(std::vector<ClusterRecord> records, const std::string& source);

    std::size_t clusterCount() const { return records_.size(); }
    const std::vector<ClusterRecord>& clusters() const { return records_; }
    // The record of cluster number `cluster` (1..clusterCount()); throws std::out_of_range.
    const ClusterRecord& cluster(std::uint32_t cluster) const { return records_.at(cluster - 1); }

private:
    std::vector<ClusterRecord> records_;
};

} // namespace coalesce::model
