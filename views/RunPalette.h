#pragma once
// One colour per compared run (ARCHITECTURE.md §7), for every view that tells runs apart: the
// stacked evolution diagrams' swatches and the observables plots. A fixed qualitative palette
// (Okabe–Ito, readable by colour-blind people and on white), repeated after its last colour. Pure,
// any thread.

#include <QColor>
#include <cstddef>

namespace coalesce::views {

// The colour of the run at `index` in the comparison (0 = the first run).
QColor runColour(std::size_t index);

} // namespace coalesce::views
