#include "model/io/ClusterRunCsvWriter.h"

#include "model/io/AtomicFileWriter.h"
#include "model/io/LabelsCsvWriter.h"

#include <algorithm>
#include <charconv>
#include <exception>
#include <future>
#include <string_view>
#include <vector>

namespace coalesce::model::io {

namespace {

// One CSV file, formatted straight into a block that goes to an atomic file when full: the
// tables have millions of short fields, so per-field string work would dominate.
class CsvFile {
public:
    CsvFile(const std::string& directory, const char* name, std::string_view header)
        : writer_(directory + "/" + name), block_(kBlockBytes + kLongestField) {
        *this << header;
        endRow();
    }

    CsvFile& operator<<(std::int64_t v) { return number(v); }
    CsvFile& operator<<(std::uint64_t v) { return number(v); }
    CsvFile& operator<<(std::uint32_t v) { return number(v); }
    CsvFile& operator<<(double v) { return number(v); }
    // Geometry derived from positions stored with ~7 digits: float precision is all it has.
    CsvFile& geometry(double v) { return number(static_cast<float>(v)); }
    CsvFile& operator<<(std::string_view text) {
        separate();
        appendText(text);
        return *this;
    }
    // Text that may hold commas (a unit such as "..., time = timestep × 0.005"), in RFC 4180
    // quotes; the text holds no quote of its own.
    CsvFile& quoted(std::string_view text) {
        separate();
        appendText("\"");
        appendText(text);
        appendText("\"");
        return *this;
    }
    // A field holding several numbers, separated by spaces ("3 7 12").
    template <typename Range> CsvFile& list(const Range& values) {
        separate();
        bool first = true;
        for (const auto v : values) {
            if (!first) {
                room();
                block_[used_++] = ' ';
            }
            first = false;
            append(v);
        }
        return *this;
    }
    CsvFile& empty() { return *this << std::string_view{}; }

    void endRow() {
        room();
        block_[used_++] = '\n';
        fresh_ = true;
    }
    void commit() {
        flush();
        writer_.commit();
    }

private:
    static constexpr std::size_t kBlockBytes = 1 << 16;
    // Room kept past the block for one field: a number, a separator, or a chunk of text.
    static constexpr std::size_t kLongestField = 64;

    template <typename T> CsvFile& number(T v) {
        separate();
        append(v);
        return *this;
    }
    template <typename T> void append(T v) {
        room();
        char* const at = block_.data() + used_;
        used_ += std::size_t(std::to_chars(at, at + kLongestField, v).ptr - at);
    }
    void appendText(std::string_view text) {
        for (std::size_t done = 0; done < text.size();) {
            const std::size_t chunk = std::min(text.size() - done, kLongestField);
            room();
            std::copy_n(text.data() + done, chunk, block_.data() + used_);
            used_ += chunk;
            done += chunk;
        }
    }
    void separate() {
        if (!fresh_) {
            room();
            block_[used_++] = ',';
        }
        fresh_ = false;
    }
    // Makes sure one field fits after used_.
    void room() {
        if (used_ >= kBlockBytes)
            flush();
    }
    void flush() {
        writer_.append(block_.data(), used_);
        used_ = 0;
    }

    AtomicFileWriter writer_;
    std::vector<char> block_;
    std::size_t used_ = 0;
    bool fresh_ = true;
};

std::uint64_t u(std::size_t v) {
    return static_cast<std::uint64_t>(v);
}

void writeLabels(const ClusterRun& run, const std::string& directory, ProgressToken& progress) {
    LabelsCsvWriter csv(directory);
    for (std::size_t f = 0; f < run.frameCount(); ++f) {
        progress.throwIfCancelled();
        const ClusterLabelSeries::Frame frame = run.labels().frame(f);
        // The series keeps the IDs ascending: the identity order.
        csv.appendFrame(f, run.timesteps()[f], *frame.ids, {}, frame.labels);
        progress.setDone(f + 1);
    }
    csv.commit();
}

void writeClusters(const ClusterRun& run, const std::string& directory) {
    CsvFile csv(directory, "clusters.csv",
                "frame,timestep,cluster,track,size,growth,mass,centre_x,centre_y,centre_z,"
                "radius_of_gyration,semi_axis_a,semi_axis_b,semi_axis_c,axis_a_x,axis_a_y,"
                "axis_a_z,axis_b_x,axis_b_y,axis_b_z,axis_c_x,axis_c_y,axis_c_z");
    for (std::size_t f = 0; f < run.frameCount(); ++f)
        for (const ClusterRecord& c : run.properties(f).clusters()) {
            csv << u(f) << run.timesteps()[f] << c.cluster << run.tracks().trackOf(f, c.cluster)
                << c.size;
            if (const auto growth = run.growth(f, c.cluster))
                csv << *growth;
            else
                csv.empty();
            csv << c.mass;
            for (const double v : {c.centre.x, c.centre.y, c.centre.z, c.radiusOfGyration,
                                   c.ellipsoid.radii.x, c.ellipsoid.radii.y, c.ellipsoid.radii.z})
                csv.geometry(v);
            for (int axis = 0; axis < 3; ++axis)
                for (int k = 0; k < 3; ++k)
                    csv.geometry(c.ellipsoid.axes[axis][k]);
            csv.endRow();
        }
    csv.commit();
}

void writeTracks(const ClusterRun& run, const std::string& directory) {
    CsvFile csv(directory, "tracks.csv",
                "track,first_frame,last_frame,first_timestep,last_timestep,frames,initial_size,"
                "final_size,max_size");
    for (std::uint32_t t = 0; t < run.tracks().trackCount(); ++t) {
        const ClusterTrack track = run.tracks().track(t);
        std::uint32_t largest = 0;
        for (const std::uint32_t size : track.sizes)
            largest = std::max(largest, size);
        csv << u(t) << u(track.firstFrame) << u(track.lastFrame())
            << run.timesteps()[track.firstFrame] << run.timesteps()[track.lastFrame()]
            << u(track.sizes.size()) << track.sizes.front() << track.sizes.back() << largest;
        csv.endRow();
    }
    csv.commit();
}

std::string_view eventName(TrackEventKind kind) {
    switch (kind) {
    case TrackEventKind::Birth:
        return "birth";
    case TrackEventKind::Death:
        return "death";
    case TrackEventKind::Continuation:
        return "continuation";
    case TrackEventKind::Merge:
        return "merge";
    case TrackEventKind::Split:
        return "split";
    }
    return "unknown";
}

void writeEvents(const ClusterRun& run, const std::string& directory) {
    CsvFile csv(directory, "events.csv", "frame,timestep,event,from_tracks,to_tracks");
    for (const TrackEvent& event : run.tracks().events()) {
        csv << u(event.frame) << run.timesteps()[event.frame] << eventName(event.kind);
        csv.list(event.from).list(event.to);
        csv.endRow();
    }
    csv.commit();
}

void writeFlowGroups(const ClusterRun& run, const std::string& directory,
                     const FlowGroupPredicate& keeps) {
    CsvFile csv(directory, "flowgroups.csv",
                "from_track,from_frame,to_track,to_frame,from_timestep,to_timestep,"
                "travel_frames,count,kept,members");
    for (const FlowGroup& group : run.flowGroups().groups()) {
        csv << group.fromTrack << u(group.fromFrame) << group.toTrack << u(group.toFrame)
            << run.timesteps()[group.fromFrame] << run.timesteps()[group.toFrame]
            << u(group.travelTime()) << u(group.count()) << std::uint32_t(keeps(group) ? 1 : 0);
        csv.list(group.members);
        csv.endRow();
    }
    csv.commit();

    CsvFile flows(directory, "track_flows.csv",
                  "track,frame,timestep,size,to_tracks,evaporated,from_tracks,condensed");
    for (std::uint32_t t = 0; t < run.tracks().trackCount(); ++t) {
        const ClusterTrack track = run.tracks().track(t);
        const TrackFlows counts = run.flowGroups().trackFlows(t);
        for (std::size_t k = 0; k < track.sizes.size(); ++k) {
            const std::size_t f = track.firstFrame + k;
            const FlowCounts& c = counts.frames[k];
            flows << t << u(f) << run.timesteps()[f] << track.sizes[k] << c.toTracks << c.evaporated
                  << c.fromTracks << c.condensed;
            flows.endRow();
        }
    }
    flows.commit();
}

// Both nucleation-rate methods side by side, one row each; the window's unit differs (frames
// for the threshold method, cluster sizes for the MFPT one) and is named in `window`.
void writeObservablesSummary(const Observables& observables, const std::string& directory) {
    CsvFile summary(directory, "observables_summary.csv",
                    "method,rate,rate_unit,critical_size,window,window_first,window_last,"
                    "r_squared,found");
    const NucleationRate& rate = observables.nucleationRate();
    const CriticalSize& critical = observables.criticalSize();
    summary << std::string_view("threshold") << rate.rate;
    summary.quoted(rate.unit);
    if (critical.found)
        summary << critical.size;
    else
        summary.empty();
    summary << std::string_view("frames") << u(rate.firstFrame) << u(rate.lastFrame)
            << rate.rSquared << std::uint32_t(rate.found ? 1 : 0);
    summary.endRow();
    const MfptRate& mfpt = observables.mfpt();
    summary << std::string_view("mfpt") << mfpt.rate;
    summary.quoted(mfpt.unit) << mfpt.criticalSize << std::string_view("sizes") << mfpt.firstSize
                              << mfpt.lastSize << mfpt.rSquared
                              << std::uint32_t(mfpt.found ? 1 : 0);
    summary.endRow();
    summary.commit();
}

void writeObservables(const ClusterRun& run, const std::string& directory) {
    const Observables& observables = run.observables();
    CsvFile csv(directory, "observables.csv",
                "frame,timestep,time,clusters,clusters_at_threshold,largest_cluster,"
                "in_clusters,in_rate_fit");
    CsvFile sizes(directory, "size_distribution.csv", "frame,timestep,size,count");
    const NucleationRate& rate = observables.nucleationRate();
    for (std::size_t f = 0; f < observables.frames().size(); ++f) {
        const FrameObservables& frame = observables.frames()[f];
        std::uint64_t clusters = 0, members = 0;
        for (const auto& [size, count] : frame.sizeDistribution) {
            clusters += count;
            members += std::uint64_t(size) * count;
            sizes << u(f) << frame.timestep << size << count;
            sizes.endRow();
        }
        const bool fitted = rate.found && f >= rate.firstFrame && f <= rate.lastFrame;
        csv << u(f) << frame.timestep << frame.time << clusters << frame.clustersAtThreshold
            << frame.largestCluster << members << std::uint32_t(fitted ? 1 : 0);
        csv.endRow();
    }
    csv.commit();
    sizes.commit();

    CsvFile growth(directory, "growth.csv", "size,grew,unchanged,shrank,total,growth_probability");
    for (const GrowthCount& count : observables.criticalSize().perSize) {
        growth << count.size << count.grew << count.unchanged << count.shrank << count.total()
               << count.growthProbability();
        growth.endRow();
    }
    growth.commit();

    CsvFile mfpt(directory, "mfpt.csv", "size,tau");
    for (const FirstPassageTime& passage : observables.mfpt().passageTimes) {
        mfpt << passage.size << passage.time;
        mfpt.endRow();
    }
    mfpt.commit();
    writeObservablesSummary(observables, directory);
}

} // namespace

void writeArtefactsCsv(const Artefacts& artefacts, const std::string& directory) {
    CsvFile csv(directory, "artefacts.csv", "kind,frame,tracks,score");
    for (const Artefact& artefact : artefacts.ranked()) {
        csv << artefactKindName(artefact.kind) << u(artefact.frame);
        csv.list(artefact.tracks) << artefact.score;
        csv.endRow();
    }
    csv.commit();
}

const std::vector<std::string>& clusterRunTableGroups() {
    static const std::vector<std::string> groups{"labels", "clusters", "tracks", "flowgroups",
                                                 "observables"};
    return groups;
}

void writeClusterRunCsv(const ClusterRun& run, const std::string& directory,
                        const FlowGroupPredicate& keepsFlowGroup, ProgressToken& progress,
                        const std::set<std::string, std::less<>>& groups) {
    const auto wanted = [&](std::string_view group) {
        return groups.empty() || groups.contains(group);
    };
    progress.setTotal(run.frameCount());
    progress.setDone(0);
    // The tables are independent: written side by side, so that a run's largest tables
    // (labels, clusters) do not queue behind each other.
    std::vector<std::future<void>> tables;
    const auto write = [&](std::string_view group, auto writer) {
        if (wanted(group))
            tables.push_back(std::async(std::launch::async, writer));
    };
    write("labels", [&] { writeLabels(run, directory, progress); });
    write("clusters", [&] { writeClusters(run, directory); });
    write("tracks", [&] {
        writeTracks(run, directory);
        writeEvents(run, directory);
    });
    write("flowgroups", [&] { writeFlowGroups(run, directory, keepsFlowGroup); });
    write("observables", [&] { writeObservables(run, directory); });
    std::exception_ptr failure;
    for (std::future<void>& table : tables) {
        try {
            table.get();
        } catch (...) {
            if (!failure)
                failure = std::current_exception();
        }
    }
    if (failure)
        std::rethrow_exception(failure);
    progress.setDone(run.frameCount());
}

} // namespace coalesce::model::io
