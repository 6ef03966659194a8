#include "algorithms/ArtefactDetector.h"

#include "algorithms/FlickerDetector.h"
#include "algorithms/RecondensationDetector.h"

namespace coalesce::algorithms {

namespace {

std::vector<model::Artefact> spanningClusters(const model::ClusterRun& run) {
    std::vector<model::Artefact> found;
    for (std::size_t f = 0; f < run.frameCount(); ++f)
        for (const model::ClusterRecord& record : run.properties(f).clusters())
            if (record.spansBox())
                found.push_back({model::ArtefactKind::BoxSpanning,
                                 f,
                                 {run.tracks().trackOf(f, record.cluster)},
                                 double(record.size)});
    return found;
}

} // namespace

const std::vector<model::ParameterDescriptor>& ArtefactDetector::parameters() {
    static const std::vector<model::ParameterDescriptor> declarations = {
        {.key = "flicker_frames",
         .label = "Flicker within",
         .type = model::ParameterType::Int,
         .defaultValue = "3",
         .minimum = 1,
         .maximum = 1e6,
         .unit = "frames",
         .help = "A split that rejoins, or a merge that splits again, this many frames later or "
                 "sooner is a flicker"},
        {.key = "recondensation_fraction",
         .label = "Recondensed share",
         .type = model::ParameterType::Double,
         .defaultValue = "0.9",
         .minimum = 0,
         .maximum = 1,
         .minimumInclusive = false,
         .help = "A flow group through the vapour carrying at least this share of its source "
                 "cluster is a recondensation"},
        {.key = "recondensation_window",
         .label = "Recondensed within",
         .type = model::ParameterType::Int,
         .defaultValue = "3",
         .minimum = 2,
         .maximum = 1e6,
         .unit = "frames",
         .help = "Only groups whose t_v - t_e is at most this (the short-time window)"},
    };
    return declarations;
}

ArtefactDetector::ArtefactDetector(const model::ParameterValues& values)
    : flickerFrames_(std::size_t(values.integer("flicker_frames"))),
      recondensationFraction_(values.real("recondensation_fraction")),
      recondensationWindow_(std::size_t(values.integer("recondensation_window"))) {}

ArtefactDetector::ArtefactDetector()
    : ArtefactDetector(model::parseParameters(parameters(), "", "artefacts")) {}

model::Artefacts ArtefactDetector::detect(const model::ClusterRun& run,
                                          model::ProgressToken& progress) const {
    progress.throwIfCancelled();
    std::vector<model::Artefact> found =
        detectFlickers(run.tracks(), run.flowGroups(), flickerFrames_);
    progress.throwIfCancelled();
    std::vector<model::Artefact> recondensed = detectRecondensations(
        run.tracks(), run.flowGroups(), recondensationWindow_, recondensationFraction_);
    found.insert(found.end(), recondensed.begin(), recondensed.end());
    progress.throwIfCancelled();
    std::vector<model::Artefact> spanning = spanningClusters(run);
    found.insert(found.end(), spanning.begin(), spanning.end());
    std::uint64_t clusterFrames = 0;
    for (std::size_t f = 0; f < run.frameCount(); ++f)
        clusterFrames += run.properties(f).clusterCount();
    return model::Artefacts(std::move(found), clusterFrames);
}

} // namespace coalesce::algorithms
