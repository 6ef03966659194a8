#pragma once
// The length unit a data set's positions and radii are in, as far as its file tells:
// GROMACS writes nm, XYZ and element-typed LAMMPS dumps Å, numbered LAMMPS types σ.

#include <optional>
#include <string_view>

namespace coalesce::model {

enum class LengthUnit {
    Unknown,   // the file does not say: lengths are used as written
    Angstrom,  // Å
    Nanometre, // nm
    Sigma,     // LJ reduced units: no fixed length in Å
};

// "Å", "nm", "σ", "as written": for labels.
std::string_view symbolOf(LengthUnit unit);
// "angstrom", "nm", "sigma", "unknown": stable spelling for JSON and settings.
std::string_view keyOf(LengthUnit unit);
// The unit spelled by keyOf(), if `key` is one.
std::optional<LengthUnit> lengthUnitOfKey(std::string_view key);
// How many Å one unit is; none for σ and Unknown, which have no fixed size.
std::optional<double> angstromsPer(LengthUnit unit);

} // namespace coalesce::model
