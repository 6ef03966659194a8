#include "algorithms/MfptFit.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <unsupported/Eigen/NonLinearOptimization>

namespace coalesce::algorithms {

namespace {

// τ(n) with the frame that first reached n, for n = 1 .. n_max (index n − 1).
struct Passage {
    model::FirstPassageTime tau;
    std::size_t frame = 0;
};

std::vector<Passage> passagesOf(std::span<const model::FrameObservables> frames) {
    std::vector<Passage> passages;
    for (std::size_t f = 0; f < frames.size(); ++f)
        for (auto n = static_cast<std::uint32_t>(passages.size() + 1);
             n <= frames[f].largestCluster; ++n)
            passages.push_back({{n, frames[f].time - frames.front().time}, f});
    return passages;
}

// Residuals (a / 2) [1 + erf(c (n − m))] − y of the parameters p = (a, c, m), with the
// Jacobian, in the form Eigen's LevenbergMarquardt calls.
class ErfResiduals {
public:
    ErfResiduals(std::vector<double> sizes, std::vector<double> taus)
        : sizes_(std::move(sizes)), taus_(std::move(taus)) {}

    int values() const { return static_cast<int>(sizes_.size()); }
    int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& residuals) const {
        for (std::size_t i = 0; i < sizes_.size(); ++i)
            residuals[Eigen::Index(i)] =
                p[0] / 2.0 * (1.0 + std::erf(p[1] * (sizes_[i] - p[2]))) - taus_[i];
        return 0;
    }
    int df(const Eigen::VectorXd& p, Eigen::MatrixXd& jacobian) const {
        for (std::size_t i = 0; i < sizes_.size(); ++i) {
            const double u = p[1] * (sizes_[i] - p[2]);
            // d/du of (a / 2) erf(u) is (a / √π) exp(−u²).
            const double slope = p[0] * std::numbers::inv_sqrtpi * std::exp(-u * u);
            const auto row = Eigen::Index(i);
            jacobian(row, 0) = (1.0 + std::erf(u)) / 2.0;
            jacobian(row, 1) = slope * (sizes_[i] - p[2]);
            jacobian(row, 2) = -slope * p[1];
        }
        return 0;
    }

private:
    std::vector<double> sizes_;
    std::vector<double> taus_;
};

struct ErfFit {
    bool converged = false;
    double tauJ = 0.0;
    double c = 0.0;
    double criticalSize = 0.0;
    double rSquared = 0.0;
};

// The fit over passages[first..last] (sizes first + 1 .. last + 1), n* started at `startSize`.
ErfFit fitWindow(const std::vector<Passage>& passages, std::size_t first, std::size_t last,
                 double startSize) {
    const double plateau = passages[last].tau.time;
    if (!(plateau > passages[first].tau.time))
        return {};
    std::vector<double> sizes, scaled;
    for (std::size_t i = first; i <= last; ++i) {
        sizes.push_back(passages[i].tau.size);
        // Scaled so that the parameters are all of order one, whatever the time unit.
        scaled.push_back(passages[i].tau.time / plateau);
    }
    const auto firstReaching = [&](double share) {
        return double(
            std::find_if(scaled.begin(), scaled.end(), [&](double y) { return y >= share; }) -
            scaled.begin());
    };
    // The erf rises from 10 % to 90 % over 2 erf⁻¹(0.8) / c = 1.81 / c.
    const double width = std::max(1.0, firstReaching(0.9) - firstReaching(0.1));
    Eigen::VectorXd p(3);
    p << 1.0, 1.81 / width, startSize;
    ErfResiduals residuals(sizes, scaled);
    Eigen::LevenbergMarquardt<ErfResiduals> solver(residuals);
    const auto status = solver.minimize(p);
    using Status = Eigen::LevenbergMarquardtSpace::Status;
    // The tolerance statuses (Ftol/Xtol/GtolTooSmall) mean no further improvement is possible:
    // converged to machine precision, as on exact data.
    const bool converged = status == Status::RelativeReductionTooSmall ||
                           status == Status::RelativeErrorTooSmall ||
                           status == Status::RelativeErrorAndReductionTooSmall ||
                           status == Status::CosinusTooSmall || status == Status::FtolTooSmall ||
                           status == Status::XtolTooSmall || status == Status::GtolTooSmall;
    if (!converged || !p.allFinite())
        return {};
    double mean = 0.0;
    for (const double y : scaled)
        mean += y;
    mean /= double(scaled.size());
    double total = 0.0;
    for (const double y : scaled)
        total += (y - mean) * (y - mean);
    Eigen::VectorXd r(sizes.size());
    residuals(p, r);
    return {.converged = true,
            .tauJ = p[0] * plateau,
            .c = p[1],
            .criticalSize = p[2],
            .rSquared = 1.0 - r.squaredNorm() / total};
}

std::string windowRuleOf(const MfptFitSettings& settings) {
    std::ostringstream rule;
    rule << "sizes from max(1, first frame's largest cluster) to ceil(" << settings.windowFactor
         << " n*), iterated from the steepest rise of tau(n) until the window repeats; at least "
         << settings.minSizes << " sizes";
    return rule.str();
}

} // namespace

std::vector<model::FirstPassageTime>
firstPassageTimes(std::span<const model::FrameObservables> frames) {
    std::vector<model::FirstPassageTime> taus;
    for (const Passage& passage : passagesOf(frames))
        taus.push_back(passage.tau);
    return taus;
}

model::MfptRate fitMfpt(std::span<const model::FrameObservables> frames,
                        std::span<const double> volumes, const MfptFitSettings& settings) {
    model::MfptRate result;
    result.unit = settings.unit;
    result.windowRule = windowRuleOf(settings);
    const std::vector<Passage> passages = passagesOf(frames);
    for (const Passage& passage : passages)
        result.passageTimes.push_back(passage.tau);
    if (passages.empty())
        return result;
    const std::size_t first = std::max<std::size_t>(1, frames.front().largestCluster) - 1;
    const std::size_t largest = passages.size() - 1;
    // The index of the last size in the window of critical size m (NaN counts as too small).
    const auto windowEnd = [&](double m) {
        const double end = std::ceil(settings.windowFactor * m) - 1.0;
        if (!(end > double(first)))
            return first;
        return end >= double(largest) ? largest : std::size_t(end);
    };
    std::size_t steepest = first;
    for (std::size_t i = first; i < largest; ++i)
        if (passages[i + 1].tau.time - passages[i].tau.time >
            passages[steepest + 1].tau.time - passages[steepest].tau.time)
            steepest = i;
    double startSize = passages[steepest].tau.size + 0.5;
    std::size_t last = windowEnd(startSize);
    std::vector<std::size_t> fitted;
    ErfFit fit;
    while (fitted.size() < kMaxWindowIterations) {
        if (last - first + 1 < settings.minSizes)
            return result;
        fit = fitWindow(passages, first, last, startSize);
        if (!fit.converged)
            return result;
        fitted.push_back(last);
        const std::size_t next = windowEnd(fit.criticalSize);
        // The kept fit is the last, over its own window: `last` must stay that window's end.
        if (std::find(fitted.begin(), fitted.end(), next) != fitted.end() ||
            fitted.size() == kMaxWindowIterations)
            break;
        last = next;
        startSize = fit.criticalSize;
    }
    const double firstSize = passages[first].tau.size, lastSize = passages[last].tau.size;
    if (!(fit.c > 0.0) || !(fit.tauJ > 0.0) || !(fit.criticalSize >= firstSize) ||
        !(fit.criticalSize <= lastSize))
        return result;
    double volume = 0.0;
    for (std::size_t f = 0; f <= passages[last].frame; ++f)
        volume += volumes[f];
    result.found = true;
    result.firstSize = passages[first].tau.size;
    result.lastSize = passages[last].tau.size;
    result.tauJ = fit.tauJ;
    result.c = fit.c;
    result.criticalSize = fit.criticalSize;
    result.volume = volume / double(passages[last].frame + 1);
    result.rate = 1.0 / (result.tauJ * result.volume);
    result.rSquared = fit.rSquared;
    return result;
}

} // namespace coalesce::algorithms
