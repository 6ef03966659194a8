#pragma once
// LAMMPS text dumps (dump atom / custom): columns by the ITEM: ATOMS header, wrapped / scaled /
// unwrapped coordinates, orthogonal and triclinic boxes, CRLF; IDs by row and type 1, each with
// a notice in the frame, where id or type columns are missing. Stateless and thread-safe; a
// frame parsed with any number of threads gives the same ParticleFrame and the same errors.

#include "model/io/TrajectoryFormat.h"

#include <cstddef>

namespace coalesce::model::io {

class LammpsDumpFormat final : public TrajectoryFormat {
public:
    struct Options {
        // Threads that parse one frame's atom lines, each a contiguous run of lines.
        unsigned threads = 1;
        // A frame is split only into runs of at least this many bytes: below, starting a
        // thread costs more than it saves.
        std::size_t minBytesPerThread = std::size_t(1) << 20;
    };

    LammpsDumpFormat();
    explicit LammpsDumpFormat(Options options);

    std::string_view name() const override { return "LAMMPS dump"; }
    std::string_view key() const override { return "lammps-dump"; }
    bool recognises(std::string_view fileName, std::string_view head) const override;
    void index(const RandomAccessFile& file, const std::string& displayName, FrameIndex& index,
               ProgressToken& progress) const override;
    ParticleFrame parse(std::string_view bytes, const FrameIndexEntry& entry,
                        const std::string& displayName) const override;
    // A dump does not say its units: element-named types ("Ar", "C") mean units real or
    // metal (Å); numbered types mean LJ reduced units (σ).
    LengthUnit lengthUnit(const ParticleFrame& first) const override;

    const Options& options() const { return options_; }

private:
    Options options_;
};

// The registered instance: parses a big frame with two threads where the machine has them,
// which halves the wait for a frame in the GUI.
const LammpsDumpFormat& lammpsDumpFormat();

} // namespace coalesce::model::io
