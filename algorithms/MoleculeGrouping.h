#pragma once
// Groups a frame's atoms into molecules by their mol IDs, so that a cluster criterion can
// cluster molecule centres, and maps the molecules' clusters back onto the atoms. Pure
// functions of their arguments, no state; thread-safe. Masses in the units of the type table.
//
// Unwrapping: each atom is placed at the minimum image of its offset from its molecule's first
// atom, so a molecule must be smaller than half the box along every periodic direction (half
// the smallest box height for triclinic cells); a larger one gets a wrong centre, silently,
// because minimum image cannot tell. Molecules in MD runs are a few bond lengths across.

#include "model/data/ClusterLabels.h"
#include "model/data/ParticleFrame.h"
#include "model/data/ParticleTypes.h"

#include <cstdint>
#include <string>
#include <vector>

namespace coalesce::algorithms {

struct MoleculeFrame {
    // One particle per molecule, in the order of the molecules' first atoms in the frame:
    // id = mol ID; position = centre of mass, wrapped into the box; velocity = centre-of-mass
    // velocity (only when the atoms have velocities); same box and timestep. Its type is the
    // atoms' type when they all share one, else the names of the distinct atom types sorted
    // and joined with '+' ("C+O" for CO and for CO2 alike): the type says which atom types
    // the molecule holds, not how many. Image flags, mol IDs and scalar columns are left out.
    model::ParticleFrame molecules;
    std::vector<double> masses;                // per molecule: the sum of its atoms' masses
    std::vector<std::uint32_t> moleculeOfAtom; // per atom (frame order): index into molecules
};

// `source` names the trajectory in errors. Throws Error when the frame has no mol column, an
// atom's mol ID is 0 (LAMMPS' "in no molecule"), a type is missing from `types` or has no
// positive mass, a position is not finite, or the frame breaks its own invariants.
MoleculeFrame groupIntoMolecules(const model::ParticleFrame& atoms,
                                 const model::ParticleTypes& types, const std::string& source);

// Per atom the cluster of its molecule. Clusters are numbered by their first atom, which keeps
// the molecules' numbers, as the ClusterLabels constructor gives them (by first molecule; the
// molecules are in first-atom order). sizes() then count atoms; min_size, in molecules, was
// applied by the criterion. Throws Error when the labels are not for `grouping`'s molecules.
model::ClusterLabels expandToAtoms(const model::ClusterLabels& moleculeLabels,
                                   const MoleculeFrame& grouping);

} // namespace coalesce::algorithms
