#include "model/io/TrajectoryFormat.h"

#include "model/data/HugePages.h"

#include <algorithm>
#include <memory>

namespace coalesce::model::io {
namespace {

// The bytes of the frame being parsed, kept per thread and reused: a fresh buffer per
// frame would be zero-filled and page-faulted in every time, which cost more than the
// parsing itself. Grows by half at least, since text frames tend to grow a little frame
// after frame (image flags gain digits); never shrinks.
class FrameBytes {
public:
    char* reserve(std::size_t bytes) {
        if (bytes > capacity_) {
            capacity_ = std::max(bytes, capacity_ + capacity_ / 2);
            data_.reset(new char[capacity_]); // default-initialised: not zero-filled
            adviseHugePages(data_.get(), capacity_);
        }
        return data_.get();
    }

private:
    std::unique_ptr<char[]> data_;
    std::size_t capacity_ = 0;
};

thread_local FrameBytes tFrameBytes;

} // namespace

ParticleFrame TrajectoryFormat::read(const RandomAccessFile& file, const FrameIndexEntry& entry,
                                     const std::string& displayName) const {
    char* bytes = tFrameBytes.reserve(entry.length);
    file.readExactly(entry.offset, entry.length, bytes);
    return parse(std::string_view(bytes, entry.length), entry, displayName);
}

LengthUnit TrajectoryFormat::lengthUnit(const ParticleFrame&) const {
    return LengthUnit::Unknown;
}

} // namespace coalesce::model::io
