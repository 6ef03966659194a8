#pragma once
// `coalesce convert IN OUT [--colour-by COLUMN]`: any readable trajectory → MMPLD
// (OUT ends in .mmpld) or Coalesce's indexed cache format (OUT ends in .coalesce).

#include <string>
#include <vector>

namespace coalesce::app {

// What `coalesce convert --help` prints.
extern const char kConvertUsage[];

int runConvertCommand(const std::vector<std::string>& arguments);

} // namespace coalesce::app
