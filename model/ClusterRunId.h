#pragma once
// How the Workbench names a cluster run while it is open (ARCHITECTURE.md §2): an id handed out
// once and never reused, so an undo step, a selection or a view can refer to a run that may
// be removed and put back. A plain value; what it names lives in model::Workbench.

#include <cstdint>

namespace coalesce::model {

using ClusterRunId = std::uint64_t;
inline constexpr ClusterRunId kNoClusterRun = 0;

} // namespace coalesce::model
