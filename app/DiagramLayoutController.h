#pragma once
// Makes the active run's evolution diagram (ARCHITECTURE.md §7) as a background job whenever
// the run or its DiagramState's filter, order, moved lines or "selected and connected only"
// change: the filter's tracks and groups, the layout (the crossing-minimising one for
// Order::Layout, ID order otherwise), the user's moves on top, and the scene the view draws.
// A change of the moved lines alone reuses the last layout. A newer request cancels the job
// still running; viewport changes start none, and nothing is computed while the diagram is not
// shown (setShown). GUI thread only; the Workbench and JobRunner must outlive it.

#include "app/JobRunner.h"
#include "model/Workbench.h"
#include "views/EvolutionDiagramScene.h"

#include <QObject>
#include <QString>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace coalesce::app {

class DiagramLayoutController : public QObject {
    Q_OBJECT

public:
    // The layout of the shown tracks (by ID) and shown groups (indices into `groups`).
    using LayoutFunction = std::function<model::DiagramLayout(
        const model::ClusterTracks& tracks, const model::FlowGroups& groups,
        const std::vector<std::uint32_t>& shownGroups, const std::vector<bool>& shownTracks,
        model::ProgressToken& progress)>;

    // What one job is given and gives back; compute() is the job, callable from a test.
    struct Request {
        std::shared_ptr<const model::ClusterRun> run;
        model::DiagramState state;
        std::vector<std::uint32_t> selectedTracks; // ascending; for "connected only"
        // The layout before moves, when the last job's still holds (only moves changed).
        std::optional<model::DiagramLayout> layout;
        std::vector<std::uint32_t> shownGroups; // with `layout`
        LayoutFunction layoutFunction;
    };
    struct Result {
        model::DiagramLayout layout; // before the user's moves
        std::vector<std::uint32_t> shownGroups;
        std::shared_ptr<const views::EvolutionDiagramScene> scene;
    };
    // Throws model::Error for filter text that does not parse, Cancelled when cancelled.
    static Result compute(const Request& request, model::ProgressToken& progress);

    DiagramLayoutController(model::Workbench& workbench, JobRunner& jobs,
                            QObject* parent = nullptr);

    // The crossing-minimising layout for Order::Layout; until one is set (or with an empty
    // function) that order is ID order too.
    void setLayoutFunction(LayoutFunction layout);
    // The tracks selected in the active run, for "selected and connected only".
    void setSelectedTracks(std::vector<std::uint32_t> tracks);
    // Whether anyone sees the diagram (its dock is open and in front); while not, changes only
    // wait, and showing it brings the scene up to date. Shown at first.
    void setShown(bool shown);

Q_SIGNALS:
    // The scene for `run`; null when there is no active run. Never for a run no longer
    // active.
    void sceneReady(coalesce::model::ClusterRunId run,
                    std::shared_ptr<const coalesce::views::EvolutionDiagramScene> scene);
    void failed(const QString& message);

private:
    // What the layout depends on; a change of anything else (moves) keeps it.
    struct LayoutKey {
        const model::ClusterRun* run = nullptr;
        std::string filter;
        model::DiagramState::Order order = model::DiagramState::Order::Layout;
        bool connectedOnly = false;
        std::vector<std::uint32_t> selectedTracks; // only with connectedOnly
        bool hasLayoutFunction = false;
        bool operator==(const LayoutKey&) const = default;
    };
    LayoutKey keyOf(const model::DiagramState& state) const;
    // Starts a job when what the scene depends on changed.
    void refresh();

    model::Workbench& workbench_;
    JobRunner& jobs_;
    LayoutFunction layoutFunction_;
    std::vector<std::uint32_t> selectedTracks_;
    bool shown_ = true;
    JobRunner::JobId job_ = 0;
    // What the last request was made from: run, key and moves.
    model::ClusterRunId requestedRun_ = model::kNoClusterRun;
    std::optional<LayoutKey> requestedKey_;
    std::map<std::uint32_t, double> requestedMoves_;
    // The last finished job's layout and its key.
    std::optional<LayoutKey> layoutKey_;
    Result last_;
};

} // namespace coalesce::app
