#pragma once
// labels.csv of `coalesce analyze`, frame by frame: the header "frame,timestep,id,cluster",
// then per frame one row per particle, by ascending ID, with its cluster (0: none). Frames
// can be appended as a labelling pass produces them, so the table of a long trajectory never
// needs its labels in memory. The file appears atomically on commit(); without it (an error,
// a cancel) no file is left. Not thread-safe: one writer per file.

#include "model/data/ClusterLabels.h"
#include "model/data/ParticleIdOrder.h"
#include "model/io/AtomicFileWriter.h"

#include <cstdint>
#include <span>
#include <string>

namespace coalesce::model::io {

class LabelsCsvWriter {
public:
    static constexpr const char* kFileName = "labels.csv";
    static constexpr const char* kHeader = "frame,timestep,id,cluster";

    // Creates DIRECTORY/labels.csv's temporary file; throws Error naming it on failure.
    explicit LabelsCsvWriter(const std::string& directory);

    // Frame `frame` (0-based index into the trajectory): labels.label(i) is the cluster of the
    // particle with ID ids[i]; `order` lists them by ascending ID (ascendingIdOrder(ids)).
    void appendFrame(std::size_t frame, std::int64_t timestep, std::span<const std::int64_t> ids,
                     const ParticleIdOrder& order, const ClusterLabels& labels);
    void commit() { file_.commit(); }

private:
    static constexpr std::size_t kBlockBytes = 1 << 20;

    AtomicFileWriter file_;
    std::string rows_; // one block of rows, reused
};

} // namespace coalesce::model::io
