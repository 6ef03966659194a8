#include "model/io/LabelsCsvWriter.h"

#include "model/data/Error.h"

#include <charconv>

namespace coalesce::model::io {

LabelsCsvWriter::LabelsCsvWriter(const std::string& directory)
    : file_(directory + "/" + kFileName) {
    rows_ = std::string(kHeader) + '\n';
    file_.append(rows_.data(), rows_.size());
}

void LabelsCsvWriter::appendFrame(std::size_t frame, std::int64_t timestep,
                                  std::span<const std::int64_t> ids, const ParticleIdOrder& order,
                                  const ClusterLabels& labels) {
    if (labels.particleCount() != ids.size())
        throw Error("frame " + std::to_string(frame) + " has " + std::to_string(ids.size()) +
                        " particle IDs but " + std::to_string(labels.particleCount()) + " labels",
                    ErrorContext::inFile(file_.path(), "labels"));
    // Every row starts with the same "frame,timestep,"; formatted once.
    char prefix[48];
    char* p = std::to_chars(prefix, prefix + 20, static_cast<std::uint64_t>(frame)).ptr;
    *p++ = ',';
    p = std::to_chars(p, p + 20, timestep).ptr;
    *p++ = ',';
    const std::size_t prefixLength = static_cast<std::size_t>(p - prefix);
    // Rows are formatted straight into a block, flushed whenever another row of the longest
    // possible kind (prefix, a 20-character ID, ',', a 10-digit label, '\n') might not fit:
    // a 10^6-particle frame never needs its whole table in memory.
    const std::size_t longestRow = prefixLength + 20 + 1 + 10 + 1;
    rows_.resize(kBlockBytes + longestRow);
    char* const begin = rows_.data();
    char* out = begin;
    for (std::size_t k = 0; k < ids.size(); ++k) {
        if (std::size_t(out - begin) >= kBlockBytes) {
            file_.append(begin, std::size_t(out - begin));
            out = begin;
        }
        const std::size_t i = order(k);
        out = std::copy(prefix, prefix + prefixLength, out);
        out = std::to_chars(out, out + 20, ids[i]).ptr;
        *out++ = ',';
        out = std::to_chars(out, out + 10, labels.label(i)).ptr;
        *out++ = '\n';
    }
    file_.append(begin, std::size_t(out - begin));
}

} // namespace coalesce::model::io
