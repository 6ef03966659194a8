#pragma once
// The ranked artefacts of one run as table rows (kind, frame, tracks, score), in the order
// model::Artefacts ranks them. GUI thread only; holds the artefacts it shows (shared, immutable).

#include "model/data/Artefacts.h"

#include <QAbstractTableModel>
#include <memory>

namespace coalesce::views {

class ArtefactTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { KindColumn, FrameColumn, TracksColumn, ScoreColumn, ColumnCount };

    explicit ArtefactTableModel(QObject* parent = nullptr);

    // nullptr: no rows.
    void setArtefacts(std::shared_ptr<const model::Artefacts> artefacts);
    // The artefact of row `row`; throws std::out_of_range for a row the table lacks.
    const model::Artefact& artefact(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    std::shared_ptr<const model::Artefacts> artefacts_;
};

} // namespace coalesce::views
