#include "app/ParticleDescription.h"

#include "model/data/ClusterRun.h"

#include <QCoreApplication>
#include <QStringList>
#include <span>

namespace coalesce::app {
namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("coalesce::app::ParticleDescription", text);
}

QString vectorText(const glm::dvec3& v) {
    return QStringLiteral("(%1, %2, %3)")
        .arg(v.x, 0, 'g', 6)
        .arg(v.y, 0, 'g', 6)
        .arg(v.z, 0, 'g', 6);
}

// "name: cluster 3", "name: vapour", or "name: not in this frame" for one run.
QString clusterInRun(const model::ClusterRun& run, const model::ParticleFrame& frame,
                     std::int64_t id) {
    const QString name = QString::fromStdString(run.info().name);
    const auto runFrame = run.frameOfTimestep(frame.timestep);
    if (!runFrame)
        return tr("%1: frame not analysed").arg(name);
    const std::uint32_t label = run.labels().labelsFor(*runFrame, std::span(&id, 1)).front();
    return label == 0 ? tr("%1: no cluster").arg(name) : tr("%1: cluster %2").arg(name).arg(label);
}

} // namespace

QStringList describeParticle(const model::Workbench& workbench, model::DataSetId dataSet,
                             const model::ParticleFrame& frame, std::size_t index) {
    if (index >= frame.size() || index >= frame.positions.size() ||
        index >= frame.typeIndices.size())
        return {};
    QStringList parts{tr("ID %1").arg(frame.ids[index]),
                      QString::fromStdString(frame.typeName(index)),
                      tr("position %1").arg(vectorText(frame.positions[index]))};
    if (index < frame.velocities.size())
        parts << tr("velocity %1").arg(vectorText(frame.velocities[index]));
    if (index < frame.moleculeIds.size())
        parts << tr("molecule %1").arg(frame.moleculeIds[index]);
    for (const model::FloatColumn& column : frame.columns)
        if (index < column.values.size())
            parts << QStringLiteral("%1 %2")
                         .arg(QString::fromStdString(column.name))
                         .arg(double(column.values[index]), 0, 'g', 6);
    for (const model::ClusterRunId id : workbench.clusterRuns(dataSet))
        if (const auto run = workbench.clusterRun(id))
            parts << clusterInRun(*run, frame, frame.ids[index]);
    return parts;
}

QStringList describeCluster(const model::ClusterRun& run, std::size_t runFrame,
                            std::uint32_t cluster) {
    if (runFrame >= run.frameCount() || cluster == 0 ||
        cluster > run.properties(runFrame).clusterCount())
        return {};
    const model::ClusterRecord& record = run.properties(runFrame).cluster(cluster);
    QStringList parts{
        tr("%1: cluster %2").arg(QString::fromStdString(run.info().name)).arg(cluster),
        tr("%1 particles").arg(record.size),
        tr("mass %1").arg(record.mass, 0, 'g', 6),
        tr("centre %1").arg(vectorText(record.centre)),
        tr("radius of gyration %1").arg(record.radiusOfGyration, 0, 'g', 6),
        tr("semi-axes %1").arg(vectorText(record.ellipsoid.radii))};
    const auto tracks = run.tracks().tracksOfFrame(runFrame);
    if (cluster <= tracks.size())
        parts << tr("track %1").arg(tracks[cluster - 1]);
    if (const auto growth = run.growth(runFrame, cluster))
        parts << tr("growth %1%2").arg(*growth > 0 ? QStringLiteral("+") : QString()).arg(*growth);
    else
        parts << tr("track born here");
    return parts;
}

} // namespace coalesce::app
