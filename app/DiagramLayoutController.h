#pragma once
// Makes the evolution diagrams the dock shows (ARCHITECTURE.md §7; model::diagramStackRuns: the
// active run, or the current data set's compared runs stacked) as background jobs, one per run,
// whenever a run or its DiagramState's filter, order, moved lines or "selected and connected
// only" change: the filter's tracks and groups, the layout (the crossing-minimising one for
// Order::Layout, ID order otherwise; for a stacked run after the first, with "align to first",
// the layout aligned to the first run's placed lines, made once that is ready), the user's
// moves on top, and the scene the view draws. A change of the moved lines alone reuses the
// last layout. A newer request for a run cancels its job still running; viewport changes start
// none, and nothing is computed while the diagram is not shown (setShown). GUI thread only; the
// Workbench and JobRunner must outlive it.

#include "app/JobRunner.h"
#include "model/DiagramStackRuns.h"
#include "model/Workbench.h"
#include "views/EvolutionDiagramScene.h"

#include <QObject>
#include <QString>
#include <cstdint>
#include <functional>
#include <map>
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
    // The same for `run`, lined up with `reference` as laid out in `referenceLayout`.
    using AlignedLayoutFunction = std::function<model::DiagramLayout(
        const model::ClusterRun& run, const std::vector<std::uint32_t>& shownGroups,
        const std::vector<bool>& shownTracks, const model::ClusterRun& reference,
        const model::DiagramLayout& referenceLayout, model::ProgressToken& progress)>;

    // What one job is given and gives back; compute() is the job, callable from a test.
    struct Request {
        std::shared_ptr<const model::ClusterRun> run;
        model::DiagramState state;
        std::vector<std::uint32_t> selectedTracks; // ascending; for "connected only"
        // The layout before moves, when the last job's still holds (only moves changed).
        std::optional<model::DiagramLayout> layout;
        std::vector<std::uint32_t> shownGroups; // with `layout`
        LayoutFunction layoutFunction;
        // Set (all three) to align Order::Layout to the reference's placed lines.
        std::shared_ptr<const model::ClusterRun> reference;
        model::DiagramLayout referenceLayout;
        AlignedLayoutFunction alignedLayoutFunction;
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
    // The aligned layout; until one is set, stacked runs are laid out each on its own.
    void setAlignedLayoutFunction(AlignedLayoutFunction layout);
    // The tracks selected in run `run`, for its "selected and connected only".
    void setSelectedTracks(model::ClusterRunId run, std::vector<std::uint32_t> tracks);
    // Whether anyone sees the diagram (its dock is open and in front); while not, changes only
    // wait, and showing it brings the scenes up to date. Shown at first.
    void setShown(bool shown);

    // The last laid-out lines of `run` before the user's moves; nullopt before its first
    // scene or for a run not shown. For tests and measures.
    std::optional<model::DiagramLayout> layoutOf(model::ClusterRunId run) const;

Q_SIGNALS:
    // The scene for `run`; (kNoClusterRun, null) when no run is shown any more. Never for a run
    // no longer shown.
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
        // Aligned: the reference run and the serial of its result laid out against; 0: not.
        model::ClusterRunId reference = model::kNoClusterRun;
        std::uint64_t referenceSerial = 0;
        bool operator==(const LayoutKey&) const = default;
    };
    // One shown run's requests and results.
    struct Slot {
        JobRunner::JobId job = 0;
        // What the last request was made from: key and moves.
        std::optional<LayoutKey> requestedKey;
        std::map<std::uint32_t, double> requestedMoves;
        // The last finished job's layout, its key and serial (counting every result).
        std::optional<LayoutKey> layoutKey;
        Result last;
        std::uint64_t serial = 0;
    };
    LayoutKey keyOf(model::ClusterRunId run, const model::DiagramState& state) const;
    // Starts the jobs for what changed.
    void refresh();
    // Starts a job for `run` unless its scene is up to date or waits for its reference.
    void refreshRun(model::ClusterRunId run, std::optional<model::ClusterRunId> alignTo);
    // Whether `slot` holds the scene of what it was last asked for.
    static bool isReady(const Slot& slot) { return slot.job == 0 && slot.last.scene != nullptr; }

    model::Workbench& workbench_;
    JobRunner& jobs_;
    LayoutFunction layoutFunction_;
    AlignedLayoutFunction alignedLayoutFunction_;
    std::map<model::ClusterRunId, std::vector<std::uint32_t>> selectedTracks_;
    bool shown_ = true;
    model::DiagramStackRuns stack_;
    std::map<model::ClusterRunId, Slot> slots_;
    std::uint64_t serials_ = 0;
};

} // namespace coalesce::app
