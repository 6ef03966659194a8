#include "views/ArtefactTableModel.h"

#include <QStringList>
#include <stdexcept>

namespace coalesce::views {

namespace {

QString kindLabel(model::ArtefactKind kind) {
    switch (kind) {
    case model::ArtefactKind::Flicker:
        return ArtefactTableModel::tr("Flicker");
    case model::ArtefactKind::Recondensation:
        return ArtefactTableModel::tr("Recondensation");
    case model::ArtefactKind::BoxSpanning:
        return ArtefactTableModel::tr("Box spanning");
    }
    return {};
}

// What a score means differs per kind (model/data/Artefacts.h): say it with the number.
QString scoreText(const model::Artefact& artefact) {
    switch (artefact.kind) {
    case model::ArtefactKind::Flicker:
        return ArtefactTableModel::tr("%1 molecules").arg(artefact.score, 0, 'f', 0);
    case model::ArtefactKind::Recondensation:
        return ArtefactTableModel::tr("%1 % carried").arg(100.0 * artefact.score, 0, 'f', 1);
    case model::ArtefactKind::BoxSpanning:
        return ArtefactTableModel::tr("size %1").arg(artefact.score, 0, 'f', 0);
    }
    return {};
}

} // namespace

ArtefactTableModel::ArtefactTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ArtefactTableModel::setArtefacts(std::shared_ptr<const model::Artefacts> artefacts) {
    beginResetModel();
    artefacts_ = std::move(artefacts);
    endResetModel();
}

const model::Artefact& ArtefactTableModel::artefact(int row) const {
    if (!artefacts_ || row < 0)
        throw std::out_of_range("no artefact row " + std::to_string(row));
    return artefacts_->ranked().at(std::size_t(row));
}

int ArtefactTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() || !artefacts_ ? 0 : int(artefacts_->ranked().size());
}

int ArtefactTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ArtefactTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount() || role != Qt::DisplayRole)
        return {};
    const model::Artefact& a = artefact(index.row());
    switch (index.column()) {
    case KindColumn:
        return kindLabel(a.kind);
    case FrameColumn:
        return qulonglong(a.frame);
    case TracksColumn: {
        QStringList ids;
        for (const std::uint32_t track : a.tracks)
            ids << QStringLiteral("#%1").arg(track);
        return ids.join(QLatin1Char(' '));
    }
    case ScoreColumn:
        return scoreText(a);
    }
    return {};
}

QVariant ArtefactTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case KindColumn:
        return tr("Kind");
    case FrameColumn:
        return tr("Frame");
    case TracksColumn:
        return tr("Tracks");
    case ScoreColumn:
        return tr("Score");
    }
    return {};
}

} // namespace coalesce::views
