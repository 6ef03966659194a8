#pragma once
// The order that lists a frame's particles by ascending ID, as the label store and
// labels.csv keep them. Frames usually come sorted (LAMMPS `dump_modify sort id`, GROMACS),
// so the common case costs one pass and no permutation.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace coalesce::model {

struct ParticleIdOrder {
    // Empty when the IDs are already ascending (the identity); otherwise order[k] is the
    // frame index of the k-th smallest ID.
    std::vector<std::uint32_t> order;

    std::size_t operator()(std::size_t k) const { return order.empty() ? k : order[k]; }
};

// Throws Error (field "id", naming `frameName`, e.g. "frame 12") when an ID repeats.
ParticleIdOrder ascendingIdOrder(std::span<const std::int64_t> ids, const std::string& frameName);

} // namespace coalesce::model
