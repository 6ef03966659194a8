#pragma once
// The fixture of the GUI tests of linked views in the real main window (MainWindowHarness and
// more): the Clusters table's rows found, clicked and read back, the shown frame's members of
// a cluster, the run's clusters by size, and the halos a change brings to the rendered 3D
// image. GUI thread; cluster numbers are those of model::ClusterRun, indices of the shown frame.

#include "app/EditHistory.h"
#include "app/MainWindow.h"
#include "tests/support/MainWindowHarness.h"
#include "views/ClusterTableModel.h"

#include <QItemSelectionModel>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace coalesce::tests {

inline bool nearColour(QRgb pixel, const QColor& colour, int tolerance) {
    return std::abs(qRed(pixel) - colour.red()) <= tolerance &&
           std::abs(qGreen(pixel) - colour.green()) <= tolerance &&
           std::abs(qBlue(pixel) - colour.blue()) <= tolerance;
}

// Where the halos of a change are: pixels that show `colour` after it and did not before.
struct HaloPixels {
    int total = 0;
    int besideMarked = 0; // of them, within a halo's reach of a marked particle's silhouette
};

class LinkedViewsHarness : public MainWindowHarness {
protected:
    using Indices = std::vector<std::size_t>;
    using Ids = std::vector<std::int64_t>;
    using Clusters = std::vector<std::uint32_t>;

    QTableView* table() { return child<QTableView>("clusterTable"); }
    QUndoStack& history() { return window().edits().stack(); }

    // The view-ready grab once the window has drawn what it last asked for.
    QImage grabView() {
        QImage image;
        eventually(
            [&] {
                image = view().grabFramebuffer();
                return !image.isNull();
            },
            kRenderTimeoutMs);
        return image;
    }

    void showFrame(std::size_t frame) {
        workbench_->setCurrentFrameIndex(frame);
        QVERIFY(waitForCurrentFrame());
    }

    // Of the shown frame, the indices of the particles in cluster `cluster` of run `run`.
    Indices membersShown(const model::ClusterRun& run, std::size_t runFrame,
                         std::uint32_t cluster) {
        const auto frame = view().frame();
        const std::vector<std::uint32_t> labels = run.labels().labelsFor(runFrame, frame->ids);
        Indices members;
        for (std::size_t i = 0; i < labels.size(); ++i)
            if (labels[i] == cluster)
                members.push_back(i);
        return members;
    }
    // Of the shown frame, the indices of the particles with these IDs (ascending).
    Indices indicesOf(std::span<const std::int64_t> ids) {
        const auto frame = view().frame();
        Indices indices;
        for (std::size_t i = 0; i < frame->ids.size(); ++i)
            if (std::binary_search(ids.begin(), ids.end(), frame->ids[i]))
                indices.push_back(i);
        return indices;
    }
    Ids idsOf(const Indices& indices) {
        Ids ids;
        for (const std::size_t i : indices)
            ids.push_back(view().frame()->ids[i]);
        std::sort(ids.begin(), ids.end());
        return ids;
    }

    // The table's row (in its sorted order) of cluster `cluster`, in sight.
    QModelIndex rowOf(std::uint32_t cluster) {
        const auto& model = dynamic_cast<const views::ClusterTableModel&>(
            *static_cast<QSortFilterProxyModel*>(table()->model())->sourceModel());
        const QModelIndex source = model.index(model.rowOfCluster(cluster), 0);
        const QModelIndex row =
            static_cast<QSortFilterProxyModel*>(table()->model())->mapFromSource(source);
        table()->scrollTo(row);
        return row;
    }
    std::uint32_t clusterAt(const QModelIndex& row) {
        return row.sibling(row.row(), views::ClusterTableModel::ClusterColumn).data().toUInt();
    }
    Clusters selectedRows() {
        Clusters clusters;
        for (const QModelIndex& row : table()->selectionModel()->selectedRows())
            clusters.push_back(clusterAt(row));
        std::sort(clusters.begin(), clusters.end());
        return clusters;
    }
    void clickRow(const QModelIndex& row, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
        QTest::mouseClick(table()->viewport(), Qt::LeftButton, modifiers,
                          table()->visualRect(row).center());
    }

    // The clusters of `run` at `frame`, largest first.
    static Clusters bySize(const model::ClusterRun& run, std::size_t frame) {
        Clusters clusters;
        for (const model::ClusterRecord& r : run.properties(frame).clusters())
            clusters.push_back(r.cluster);
        std::stable_sort(clusters.begin(), clusters.end(), [&](std::uint32_t a, std::uint32_t b) {
            return run.properties(frame).cluster(a).size > run.properties(frame).cluster(b).size;
        });
        return clusters;
    }

    HaloPixels haloPixels(const QImage& before, const QImage& after, const QColor& colour,
                          const Indices& marked) {
        std::vector<ProjectedParticle> outlines;
        for (const ProjectedParticle& p : projectParticles(after))
            if (std::binary_search(marked.begin(), marked.end(), p.index))
                outlines.push_back(p);
        HaloPixels pixels;
        for (int y = 0; y < after.height(); ++y)
            for (int x = 0; x < after.width(); ++x) {
                if (!nearColour(after.pixel(x, y), colour, 40) ||
                    nearColour(before.pixel(x, y), colour, 40))
                    continue;
                ++pixels.total;
                const glm::dvec2 at(x + 0.5, y + 0.5);
                pixels.besideMarked +=
                    std::any_of(outlines.begin(), outlines.end(), [&](const ProjectedParticle& p) {
                        const double d = glm::length(at - p.centre);
                        return d > p.radiusPixels - 2.0 && d < p.radiusPixels + 5.0;
                    });
            }
        return pixels;
    }
    // Whether the halos of `halo` are many and all but a few beside the marked particles.
    static bool haloAroundMarked(const HaloPixels& halo, int atLeast) {
        return halo.total > atLeast && halo.besideMarked >= 0.95 * halo.total;
    }
};

} // namespace coalesce::tests
