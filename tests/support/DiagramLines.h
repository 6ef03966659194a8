#pragma once
// Where a track's line is in an evolution diagram, for the GUI tests that click and look at it:
// its scene line (a QtTest failure when the track has none) and a pixel on it at a frame.

#include "views/EvolutionDiagram.h"

#include <QPoint>
#include <QPointF>
#include <QString>
#include <QTest>
#include <cstddef>
#include <cstdint>

namespace coalesce::tests {

inline const views::EvolutionDiagramScene::Line& lineOf(const views::EvolutionDiagram& diagram,
                                                        std::uint32_t track) {
    const auto line = diagram.scene().lineOfTrack(track);
    if (!line)
        QTest::qFail(qPrintable(QStringLiteral("track %1 has no line").arg(track)), __FILE__,
                     __LINE__);
    return diagram.scene().lines()[line.value_or(0)];
}

// The centre of `track`'s line at `frame`, in the diagram's pixels.
inline QPoint pixelOnLine(const views::EvolutionDiagram& diagram, std::uint32_t track,
                          std::size_t frame) {
    return diagram.transform()
        .toPixel(QPointF(double(frame), lineOf(diagram, track).centre))
        .toPoint();
}

} // namespace coalesce::tests
