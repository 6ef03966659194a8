#include "model/data/Artefacts.h"

#include <algorithm>
#include <set>
#include <tuple>

namespace coalesce::model {

std::string_view artefactKindName(ArtefactKind kind) {
    switch (kind) {
    case ArtefactKind::Flicker:
        return "flicker";
    case ArtefactKind::Recondensation:
        return "recondensation";
    case ArtefactKind::BoxSpanning:
        return "box_spanning";
    }
    return "unknown";
}

Artefacts::Artefacts(std::vector<Artefact> found, std::uint64_t clusterFrames)
    : ranked_(std::move(found)), clusterFrames_(clusterFrames) {
    const auto key = [](const Artefact& a) { return std::tuple(a.kind, -a.score, a.frame); };
    std::ranges::sort(ranked_, [&key](const Artefact& a, const Artefact& b) {
        return key(a) != key(b) ? key(a) < key(b) : a.tracks < b.tracks;
    });
    std::set<std::size_t> spanning;
    for (const Artefact& artefact : ranked_)
        if (artefact.kind == ArtefactKind::BoxSpanning)
            spanning.insert(artefact.frame);
    spanningFrames_ = spanning.size();
}

std::size_t Artefacts::count(ArtefactKind kind) const {
    return std::size_t(std::ranges::count(ranked_, kind, &Artefact::kind));
}

double Artefacts::flickerRatePerThousand() const {
    if (clusterFrames_ == 0)
        return 0.0;
    return 1000.0 * double(count(ArtefactKind::Flicker)) / double(clusterFrames_);
}

} // namespace coalesce::model
