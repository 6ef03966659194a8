#pragma once
// The file names of an image sequence: a name with one run of '#' that each frame's number
// replaces, zero-padded to the run's length ("out/frame_####.png", frame 7 →
// "out/frame_0007.png"; numbers longer than the run keep all their digits). A value type.

#include <cstddef>
#include <string>

namespace coalesce::app {

class FrameFilePattern {
public:
    // Throws model::Error naming the pattern when it has no run of '#' or more than one.
    explicit FrameFilePattern(const std::string& pattern);

    std::string fileFor(std::size_t frame) const;

private:
    std::string prefix_;
    std::string suffix_;
    std::size_t digits_ = 0;
};

} // namespace coalesce::app
