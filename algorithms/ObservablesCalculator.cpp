#include "algorithms/ObservablesCalculator.h"

#include "algorithms/MfptFit.h"
#include "model/data/Error.h"

#include <algorithm>
#include <limits>
#include <map>
#include <sstream>

namespace coalesce::algorithms {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct LineFit {
    double slope = 0.0;
    double rSquared = 0.0;
};

// Least-squares line through (x[i], y[i]), i in [first, last]; centred sums keep it accurate
// for large timesteps.
LineFit fitLine(const std::vector<model::FrameObservables>& frames, std::size_t first,
                std::size_t last) {
    const double n = double(last - first + 1);
    double meanX = 0.0, meanY = 0.0;
    for (std::size_t i = first; i <= last; ++i) {
        meanX += frames[i].time;
        meanY += frames[i].clustersAtThreshold;
    }
    meanX /= n;
    meanY /= n;
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (std::size_t i = first; i <= last; ++i) {
        const double dx = frames[i].time - meanX;
        const double dy = frames[i].clustersAtThreshold - meanY;
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    LineFit fit;
    fit.slope = sxy / sxx;
    // A constant series has no variance to explain; it is no growth regime either way.
    fit.rSquared = syy == 0.0 ? 0.0 : (sxy * sxy) / (sxx * syy);
    return fit;
}

std::string formatNumber(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

// "WHAT / (length^3 · timestep)", or per time when a timestep is not the time unit.
std::string rateUnit(const std::string& what, double dt) {
    return dt == 1.0 ? what + " / (length^3 · timestep)"
                     : what + " / (length^3 · time), time = timestep × " + formatNumber(dt);
}

} // namespace

const std::vector<model::ParameterDescriptor>& ObservablesCalculator::parameters() {
    static const std::vector<model::ParameterDescriptor> declarations{
        {.key = "n_threshold",
         .label = "Threshold size",
         .type = model::ParameterType::Int,
         .defaultValue = "10",
         .minimum = 1,
         .maximum = kInf,
         .unit = "molecules",
         .help = "N(t) counts the clusters with at least this many molecules."},
        {.key = "dt",
         .label = "Time per timestep",
         .type = model::ParameterType::Double,
         .defaultValue = "1",
         .minimum = 0.0,
         .maximum = kInf,
         .minimumInclusive = false,
         .unit = "time",
         .help = "Time = timestep × dt; 1 gives the rate per timestep."},
        {.key = "fit_r2",
         .label = "Minimum R² of the rate fit",
         .type = model::ParameterType::Double,
         .defaultValue = "0.98",
         .minimum = 0.0,
         .maximum = 1.0,
         .help = "The growth window is the longest one from the first rise whose line fits "
                 "N(t) at least this well."},
        {.key = "fit_min_frames",
         .label = "Minimum frames of the rate fit",
         .type = model::ParameterType::Int,
         .defaultValue = "3",
         .minimum = 2,
         .maximum = kInf,
         .unit = "frames",
         .help = "Shorter windows give no rate."},
        {.key = "growth_min_samples",
         .label = "Minimum samples per size",
         .type = model::ParameterType::Int,
         .defaultValue = "10",
         .minimum = 1,
         .maximum = kInf,
         .unit = "clusters",
         .help = "Sizes observed fewer times are reported but not used to locate n*."},
        {.key = "mfpt_window",
         .label = "MFPT fit window",
         .type = model::ParameterType::Double,
         .defaultValue = "2",
         .minimum = 1.0,
         .maximum = kInf,
         .minimumInclusive = false,
         .unit = "× n*",
         .help = "The mean-first-passage-time fit covers sizes up to this multiple of its n*, "
                 "found by iteration."},
        {.key = "mfpt_min_sizes",
         .label = "Minimum sizes of the MFPT fit",
         .type = model::ParameterType::Int,
         .defaultValue = "5",
         .minimum = 4,
         .maximum = kInf,
         .unit = "sizes",
         .help = "Shorter MFPT fit windows give no rate."},
    };
    return declarations;
}

ObservablesCalculator::ObservablesCalculator(const model::ParameterValues& values,
                                             std::string source)
    : source_(std::move(source)),
      threshold_(static_cast<std::uint32_t>(values.integer("n_threshold"))), dt_(values.real("dt")),
      minRSquared_(values.real("fit_r2")),
      minFitFrames_(static_cast<std::size_t>(values.integer("fit_min_frames"))),
      minGrowthSamples_(static_cast<std::uint32_t>(values.integer("growth_min_samples"))),
      mfptWindowFactor_(values.real("mfpt_window")),
      mfptMinSizes_(static_cast<std::size_t>(values.integer("mfpt_min_sizes"))) {}

void ObservablesCalculator::addFrame(std::int64_t timestep, double boxVolume,
                                     const model::ClusterLabels& labels) {
    const std::string frameName = "frame " + std::to_string(frames_.size());
    if (!frames_.empty() && timestep <= frames_.back().timestep)
        throw model::Error("Observables need increasing timesteps",
                           model::ErrorContext::inFile(source_, frameName + " timestep",
                                                       std::to_string(timestep)));
    if (!(boxVolume > 0.0) || boxVolume == kInf)
        throw model::Error("Observables need a box of positive, finite volume",
                           model::ErrorContext::inFile(source_, frameName + " box volume",
                                                       formatNumber(boxVolume)));
    model::FrameObservables frame;
    frame.timestep = timestep;
    frame.time = double(timestep) * dt_;
    std::map<std::uint32_t, std::uint32_t> histogram;
    for (const std::uint32_t size : labels.sizes()) {
        ++histogram[size];
        frame.clustersAtThreshold += size >= threshold_;
        frame.largestCluster = std::max(frame.largestCluster, size);
    }
    frame.sizeDistribution.assign(histogram.begin(), histogram.end());
    frames_.push_back(std::move(frame));
    volumes_.push_back(boxVolume);
}

model::NucleationRate ObservablesCalculator::fitRate() const {
    model::NucleationRate rate;
    rate.windowRule = "longest window from the first rise of N(>= " + std::to_string(threshold_) +
                      ") with a rising least-squares line, R² >= " + formatNumber(minRSquared_) +
                      ", at least " + std::to_string(minFitFrames_) + " frames";
    rate.unit = rateUnit("clusters", dt_);
    std::size_t start = 0;
    while (start + 1 < frames_.size() &&
           frames_[start + 1].clustersAtThreshold <= frames_[start].clustersAtThreshold)
        ++start;
    for (std::size_t last = frames_.size(); last-- > start;) {
        if (last - start + 1 < minFitFrames_)
            break;
        const LineFit fit = fitLine(frames_, start, last);
        if (fit.slope > 0.0 && fit.rSquared >= minRSquared_) {
            rate.found = true;
            rate.firstFrame = start;
            rate.lastFrame = last;
            rate.slope = fit.slope;
            rate.rSquared = fit.rSquared;
            double volume = 0.0;
            for (std::size_t i = start; i <= last; ++i)
                volume += volumes_[i];
            rate.volume = volume / double(last - start + 1);
            rate.rate = rate.slope / rate.volume;
            break;
        }
    }
    return rate;
}

model::CriticalSize ObservablesCalculator::criticalSize(const model::ClusterTracks& tracks) const {
    std::map<std::uint32_t, model::GrowthCount> counts;
    for (const model::ClusterTrack& track : tracks.tracks()) {
        for (std::size_t i = 0; i + 1 < track.sizes.size(); ++i) {
            model::GrowthCount& count = counts[track.sizes[i]];
            count.size = track.sizes[i];
            const std::uint32_t next = track.sizes[i + 1];
            if (next > track.sizes[i])
                ++count.grew;
            else if (next == track.sizes[i])
                ++count.unchanged;
            else
                ++count.shrank;
        }
    }
    model::CriticalSize result;
    const model::GrowthCount* previous = nullptr;
    for (const auto& [size, count] : counts) {
        result.perSize.push_back(count);
        if (result.found || count.total() < minGrowthSamples_)
            continue;
        const double p = count.growthProbability();
        if (p >= 0.5 && previous != nullptr) {
            const double p0 = previous->growthProbability();
            const double fraction = (0.5 - p0) / (p - p0);
            result.size = previous->size + fraction * double(size - previous->size);
            result.found = true;
        }
        // Only a kept size below 0.5 can open a crossing.
        previous = p < 0.5 ? &count : nullptr;
    }
    return result;
}

model::Observables ObservablesCalculator::finish(const model::ClusterTracks& tracks) {
    if (tracks.frameCount() != frames_.size())
        throw model::Error("The cluster tracks cover another number of frames than the labels",
                           model::ErrorContext::inFile(source_, "track frames",
                                                       std::to_string(tracks.frameCount())));
    model::NucleationRate rate = fitRate();
    model::CriticalSize critical = criticalSize(tracks);
    model::MfptRate mfpt = fitMfpt(
        frames_, volumes_,
        {.windowFactor = mfptWindowFactor_, .minSizes = mfptMinSizes_, .unit = rateUnit("1", dt_)});
    model::Observables observables(threshold_, std::move(frames_), std::move(rate),
                                   std::move(critical), std::move(mfpt));
    frames_.clear();
    volumes_.clear();
    return observables;
}

} // namespace coalesce::algorithms
