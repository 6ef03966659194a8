#pragma once
// `coalesce info FILE [--json]`: what a trajectory holds — frames, particles per frame,
// box, columns, types — without loading more than the first frame.

#include <string>
#include <vector>

namespace coalesce::app {

// What `coalesce info --help` prints.
extern const char kInfoUsage[];

int runInfoCommand(const std::vector<std::string>& arguments);

} // namespace coalesce::app
