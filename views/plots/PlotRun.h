#pragma once
// One run as the observables plots draw it (ARCHITECTURE.md §7): the run, the name its rows
// carry in copied and exported tables, the title its legend entry shows and its colour
// (views/RunPalette). Plain value; the run is shared, immutable.

#include "model/ClusterRunId.h"
#include "model/data/ClusterRun.h"

#include <QColor>
#include <QString>
#include <memory>

namespace coalesce::views {

struct PlotRun {
    model::ClusterRunId id = model::kNoClusterRun;
    std::shared_ptr<const model::ClusterRun> run; // never null
    QString name;
    QString title;
    QColor colour;
};

} // namespace coalesce::views
