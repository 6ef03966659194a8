#pragma once
// Reads XYZ trajectories, plain and extended (ASE / libAtoms / QUIP), one or many
// frames. Stateless and thread-safe.
//
// A frame is a line with the atom count, a comment line, then one row per atom.
// Plain XYZ rows are `species x y z [more]`; further numeric columns become float
// columns "column5", "column6", ... (numbered by field, as the file has no names), and
// non-numeric ones are skipped. Extended XYZ puts key=value pairs in the comment line
// (values may be quoted with "..." or '...' or {...}, spaces around '=' are allowed):
// - Lattice="ax ay az bx by bz cx cy cz": the three cell vectors; Origin="x y z" its
//   origin (default 0); pbc="T T F" the periodic axes (default: all periodic when a
//   Lattice is given; without a Lattice there is no box and nothing is periodic).
// - Properties=name:type:count:...: the columns, in any order. species / type_name →
//   type names; pos → positions; vel / velo / velocities → velocities; id → IDs;
//   other R and I columns → float columns, several components as "name.0", "name.1",
//   ...; L (logical) → a 0/1 float column; other S (string) columns are skipped.
// - Timestep= or step= (whole numbers) give the timestep, else Time= when it is a
//   whole number, else the frame number (0-based).
// - OpenBabel's periodic extension: "%PBC" anywhere in the comment line means that the
//   rows are followed (after blank lines) by "Vector1 ax ay az", "Vector2 ...",
//   "Vector3 ..." and "Offset ox oy oz": a box periodic on all axes with that origin. All
//   four lines are required, in that order; Lattice= is then ignored.
// Without a species column every atom has the type "1".
// IDs come from an `id` column when there is one, else they are the running index
// 1..N within the frame (so they only match between frames when the rows keep their
// order). A numeric species must be a positive integer (a LAMMPS type or an atomic
// number). Blank lines between frames are skipped. Lengths and velocities are kept in
// the file's units.

#include "model/io/TrajectoryFormat.h"

namespace coalesce::model::io {

class ExtendedXyzFormat final : public TrajectoryFormat {
public:
    std::string_view name() const override { return "XYZ / extended XYZ"; }
    std::string_view key() const override { return "xyz"; }
    bool recognises(std::string_view fileName, std::string_view head) const override;
    void index(const RandomAccessFile& file, const std::string& displayName, FrameIndex& index,
               ProgressToken& progress) const override;
    ParticleFrame parse(std::string_view bytes, const FrameIndexEntry& entry,
                        const std::string& displayName) const override;
    // XYZ is written in Å by every program that writes it (ASE, VMD, OVITO).
    LengthUnit lengthUnit(const ParticleFrame&) const override { return LengthUnit::Angstrom; }
};

const TrajectoryFormat& extendedXyzFormat();

} // namespace coalesce::model::io
