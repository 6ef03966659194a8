#include "algorithms/ClusterAnalysis.h"

#include "algorithms/ClusterPropertiesCalculator.h"
#include "algorithms/ClusterTracker.h"
#include "algorithms/FlowGroupExtractor.h"
#include "algorithms/FlowGroupPositionExtractor.h"
#include "algorithms/FrameLabelling.h"
#include "algorithms/MoleculeGrouping.h"
#include "algorithms/ObservablesCalculator.h"
#include "model/data/Error.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <future>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

namespace coalesce::algorithms {

namespace {

// What the ordered stage needs of one frame; the frame itself is dropped once labelled.
struct LabelledFrame {
    std::vector<std::int64_t> ids;
    std::int64_t timestep = 0;
    double volume = 0.0;
    std::vector<model::ClusterLabels> labels;         // per run
    std::vector<model::ClusterProperties> properties; // per run; empty in a labels-only pass
    // For the flow groups' positions, also empty in a labels-only pass: the box, per atom its
    // position and, when a run groups atoms into molecules, its molecule's centre of mass.
    model::Box box;
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> moleculeCentres;

    // Where run `request` has each particle.
    std::span<const glm::dvec3> positionsFor(const ClusterRunRequest& request) const {
        return request.molecules ? moleculeCentres : positions;
    }
};

// The growing result of one run while frames stream through it in order.
struct RunBuilder {
    const ClusterRunRequest* request;
    ClusterTracker tracker;
    FlowGroupPositionExtractor positions;
    ObservablesCalculator observables;
    model::ClusterLabelSeries labels;
    std::vector<model::ClusterProperties> properties;
};

// Every run's labels of one frame: runs on atoms and runs on molecule centres each share
// their neighbour searches (labelWithEach), and the molecules are grouped once. With
// `moleculeCentres`, per atom its molecule's centre goes there when a run groups molecules.
std::vector<model::ClusterLabels>
labelRuns(const std::vector<ClusterRunRequest>& requests, const model::ParticleFrame& frame,
          const model::ParticleTypes& types, model::ProgressToken& progress,
          const std::string& source, std::vector<glm::dvec3>* moleculeCentres) {
    std::vector<model::ClusterLabels> labels(requests.size());
    for (const bool molecules : {false, true}) {
        std::vector<CriterionUse> uses;
        std::vector<std::size_t> runs;
        for (std::size_t r = 0; r < requests.size(); ++r)
            if (requests[r].molecules == molecules) {
                uses.push_back({requests[r].criterion, &requests[r].values});
                runs.push_back(r);
            }
        if (uses.empty())
            continue;
        if (!molecules) {
            std::vector<model::ClusterLabels> own =
                labelWithEach(frame, types, uses, progress, source);
            for (std::size_t k = 0; k < runs.size(); ++k)
                labels[runs[k]] = std::move(own[k]);
            continue;
        }
        const MoleculeFrame grouping = groupIntoMolecules(frame, types, source);
        if (moleculeCentres)
            for (const std::uint32_t molecule : grouping.moleculeOfAtom)
                moleculeCentres->push_back(grouping.molecules.positions[molecule]);
        std::vector<model::ClusterLabels> own =
            labelWithEach(grouping.molecules, types, uses, progress, source);
        for (std::size_t k = 0; k < runs.size(); ++k)
            labels[runs[k]] = expandToAtoms(own[k], grouping);
    }
    return labels;
}

LabelledFrame labelAll(const std::vector<ClusterRunRequest>& requests,
                       const model::ParticleFrame& frame, const model::ParticleTypes& types,
                       bool withProperties, model::ProgressToken& progress,
                       const std::string& source) {
    LabelledFrame out;
    out.timestep = frame.timestep;
    out.volume = frame.box.volume();
    out.labels = labelRuns(requests, frame, types, progress, source,
                           withProperties ? &out.moleculeCentres : nullptr);
    if (withProperties) {
        for (std::size_t r = 0; r < requests.size(); ++r)
            out.properties.push_back(ClusterPropertiesCalculator::compute(
                frame, types, out.labels[r], requests[r].criterion->linkRange(requests[r].values),
                source));
        out.box = frame.box;
        out.positions = frame.positions;
    }
    out.ids = frame.ids;
    return out;
}

// Reads and labels frames on worker threads; hands them out in frame order. At most
// `window` frames are labelled ahead of the consumer, bounding memory.
class OrderedFrameLabeller {
public:
    OrderedFrameLabeller(const model::Trajectory& trajectory, const model::ParticleTypes& types,
                         const std::vector<ClusterRunRequest>& requests, bool withProperties,
                         unsigned threads, model::ProgressToken& progress)
        : trajectory_(trajectory), types_(types), requests_(requests),
          withProperties_(withProperties), progress_(progress), window_(2 * threads),
          slots_(window_) {
        for (unsigned t = 0; t < threads; ++t)
            workers_.emplace_back([this] { work(); });
    }

    ~OrderedFrameLabeller() {
        {
            std::lock_guard lock(mutex_);
            stopping_ = true;
        }
        changed_.notify_all();
        workers_.clear(); // joins
    }

    // Frame `index` (the next in order); rethrows a worker's error.
    LabelledFrame take(std::size_t index) {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return failure_ || slots_[index % window_].has_value(); });
        if (failure_)
            std::rethrow_exception(failure_);
        LabelledFrame frame = std::move(*slots_[index % window_]);
        slots_[index % window_].reset();
        consumed_ = index + 1;
        lock.unlock();
        changed_.notify_all();
        return frame;
    }

private:
    void work() {
        const std::size_t count = trajectory_.frameCount();
        for (;;) {
            std::size_t index = 0;
            {
                std::unique_lock lock(mutex_);
                changed_.wait(lock, [&] {
                    return stopping_ || failure_ || next_ >= count || next_ < consumed_ + window_;
                });
                if (stopping_ || failure_ || next_ >= count)
                    return;
                index = next_++;
            }
            try {
                const auto frame = trajectory_.frames->readFrame(index);
                LabelledFrame labelled = labelAll(requests_, *frame, types_, withProperties_,
                                                  progress_, trajectory_.path);
                std::lock_guard lock(mutex_);
                slots_[index % window_] = std::move(labelled);
            } catch (...) {
                std::lock_guard lock(mutex_);
                if (!failure_)
                    failure_ = std::current_exception();
            }
            changed_.notify_all();
        }
    }

    const model::Trajectory& trajectory_;
    const model::ParticleTypes& types_;
    const std::vector<ClusterRunRequest>& requests_;
    const bool withProperties_;
    model::ProgressToken& progress_;
    const std::size_t window_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<std::optional<LabelledFrame>> slots_;
    std::size_t next_ = 0;
    std::size_t consumed_ = 0;
    bool stopping_ = false;
    std::exception_ptr failure_;
    std::vector<std::jthread> workers_; // last: joined before the state above goes away
};

// The second pass of one run: tracks, flow groups (they need each frame's final cluster →
// track map, so they read the compactly stored labels again, not the trajectory) and the
// observables; then the immutable run.
std::shared_ptr<const model::ClusterRun> finishRun(RunBuilder& run,
                                                   const std::vector<std::int64_t>& timesteps,
                                                   const model::ParameterValues& observableValues,
                                                   const std::string& source,
                                                   model::ProgressToken& progress) {
    model::ClusterTracks tracks = run.tracker.finish();
    FlowGroupExtractor extractor(tracks);
    for (std::size_t f = 0; f < timesteps.size(); ++f) {
        progress.throwIfCancelled();
        const model::ClusterLabelSeries::Frame frame = run.labels.frame(f);
        extractor.addFrame(*frame.ids, frame.labels);
    }
    model::FlowGroups flowGroups = extractor.finish();
    model::FlowGroupPositions flowGroupPositions = run.positions.finish(flowGroups);
    model::Observables observables = run.observables.finish(tracks);
    const ClusterRunRequest& request = *run.request;
    model::ClusterRunInfo info{
        request.name,
        std::string(request.criterion->kind()),
        request.parameterText(),
        request.title(),
        request.molecules,
        model::formatParameters(ObservablesCalculator::parameters(), observableValues),
        source};
    return std::make_shared<const model::ClusterRun>(
        std::move(info), timesteps, std::move(run.labels), std::move(run.properties),
        std::move(tracks), std::move(flowGroups), std::move(flowGroupPositions),
        std::move(observables));
}

void checkRequests(const std::vector<ClusterRunRequest>& requests, const std::string& source) {
    if (requests.empty())
        throw model::Error("no criterion to run", model::ErrorContext::inFile(source, "criterion"));
    std::set<std::string> names;
    for (const ClusterRunRequest& request : requests) {
        if (!names.insert(request.name).second)
            throw model::Error("two runs are named '" + request.name +
                                   "'; give each run its own name=",
                               model::ErrorContext::inFile(source, "name", request.name));
        if (request.molecules && !request.criterion->supportsMolecules())
            throw model::Error("the " + std::string(request.criterion->title()) +
                                   " criterion works on atoms (its parameters are per atom "
                                   "type); run it without molecules=true",
                               model::ErrorContext::inFile(source, "molecules", "true"));
    }
}

// Labelling threads: as asked (0: one per core), at most one per frame.
unsigned labellingThreads(unsigned requested, std::size_t frameCount) {
    const unsigned threads =
        std::max(1u, requested != 0 ? requested : std::thread::hardware_concurrency());
    return unsigned(std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(frameCount, 1)));
}

} // namespace

std::vector<std::shared_ptr<const model::ClusterRun>>
ClusterAnalysis::run(const model::Trajectory& trajectory, const model::ParticleTypes& types,
                     const std::vector<ClusterRunRequest>& requests,
                     const ClusterAnalysisOptions& options, model::ProgressToken& progress) {
    checkRequests(requests, trajectory.path);
    const model::ParameterValues observableValues = model::parseParameters(
        ObservablesCalculator::parameters(), options.observables, "observables");
    const std::size_t frameCount = trajectory.frameCount();
    progress.setTotal(frameCount + 1); // + the flow-group pass
    progress.setDone(0);

    std::vector<RunBuilder> builders;
    builders.reserve(requests.size());
    for (const ClusterRunRequest& request : requests)
        builders.push_back(
            {&request, {}, {}, ObservablesCalculator(observableValues, trajectory.path), {}, {}});
    std::vector<std::int64_t> timesteps;
    const unsigned threads = labellingThreads(options.threads, frameCount);
    {
        OrderedFrameLabeller labeller(trajectory, types, requests, true, threads, progress);
        for (std::size_t f = 0; f < frameCount; ++f) {
            progress.throwIfCancelled();
            LabelledFrame frame = labeller.take(f);
            timesteps.push_back(frame.timestep);
            for (std::size_t r = 0; r < builders.size(); ++r) {
                RunBuilder& run = builders[r];
                run.tracker.addFrame(frame.ids, frame.labels[r]);
                // While this frame's positions and the previous one's are at hand.
                run.positions.addFrame({frame.ids, frame.labels[r], run.tracker.tracksOfLastFrame(),
                                        frame.positionsFor(*run.request), frame.properties[r],
                                        frame.box});
                run.observables.addFrame(frame.timestep, frame.volume, frame.labels[r]);
                run.labels.append(frame.ids, frame.labels[r]);
                run.properties.push_back(std::move(frame.properties[r]));
            }
            progress.setDone(f + 1);
        }
    }

    // The runs' second passes are independent: one thread per run, as many as allowed.
    std::vector<std::shared_ptr<const model::ClusterRun>> runs(builders.size());
    std::atomic<std::size_t> nextRun{0};
    const auto finishRuns = [&] {
        for (std::size_t r = nextRun++; r < builders.size(); r = nextRun++)
            runs[r] =
                finishRun(builders[r], timesteps, observableValues, trajectory.path, progress);
    };
    std::vector<std::future<void>> helpers;
    for (std::size_t t = 1; t < std::min<std::size_t>(threads, builders.size()); ++t)
        helpers.push_back(std::async(std::launch::async, finishRuns));
    finishRuns();
    for (auto& helper : helpers)
        helper.get(); // rethrows a helper's error
    progress.setDone(frameCount + 1);
    return runs;
}

void ClusterAnalysis::label(const model::Trajectory& trajectory, const model::ParticleTypes& types,
                            const std::vector<ClusterRunRequest>& requests, unsigned threads,
                            model::ProgressToken& progress, const FrameLabelsSink& sink) {
    checkRequests(requests, trajectory.path);
    const std::size_t frameCount = trajectory.frameCount();
    progress.setTotal(frameCount);
    progress.setDone(0);
    OrderedFrameLabeller labeller(trajectory, types, requests, false,
                                  labellingThreads(threads, frameCount), progress);
    for (std::size_t f = 0; f < frameCount; ++f) {
        progress.throwIfCancelled();
        const LabelledFrame frame = labeller.take(f);
        sink({f, frame.timestep, frame.ids, frame.labels});
        progress.setDone(f + 1);
    }
}

} // namespace coalesce::algorithms
