#pragma once
// What the main window says about one picked particle: ID, type, position, velocity, every
// column of its frame, and its cluster in each cluster run of its data set, one item each.

#include "model/Workbench.h"
#include "model/data/ParticleFrame.h"

#include <QStringList>
#include <cstddef>

namespace coalesce::app {

// `index` into `frame`, a frame of data set `dataSet`; empty for an index out of range.
QStringList describeParticle(const model::Workbench& workbench, model::DataSetId dataSet,
                             const model::ParticleFrame& frame, std::size_t index);

} // namespace coalesce::app
