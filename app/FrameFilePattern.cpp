#include "app/FrameFilePattern.h"

#include "model/data/Error.h"

namespace coalesce::app {

FrameFilePattern::FrameFilePattern(const std::string& pattern) {
    const std::size_t first = pattern.find('#');
    const std::size_t end =
        first == std::string::npos ? first : pattern.find_first_not_of('#', first);
    if (first == std::string::npos)
        throw model::Error("an image sequence needs a run of '#' in the file name for the frame "
                           "number, e.g. frame_####.png",
                           model::ErrorContext::inFile(pattern));
    if (end != std::string::npos && pattern.find('#', end) != std::string::npos)
        throw model::Error("the file name has more than one run of '#'; one gives the frame "
                           "number",
                           model::ErrorContext::inFile(pattern));
    prefix_ = pattern.substr(0, first);
    suffix_ = end == std::string::npos ? std::string() : pattern.substr(end);
    digits_ = (end == std::string::npos ? pattern.size() : end) - first;
}

std::string FrameFilePattern::fileFor(std::size_t frame) const {
    const std::string number = std::to_string(frame);
    const std::size_t padding = number.size() < digits_ ? digits_ - number.size() : 0;
    return prefix_ + std::string(padding, '0') + number + suffix_;
}

} // namespace coalesce::app
