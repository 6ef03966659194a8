#include "algorithms/TrackOrderSweep.h"

#include "algorithms/FenwickTree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace coalesce::algorithms {

namespace {

constexpr std::uint32_t kNoRank = UINT32_MAX;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// How strongly a track holds on to its place in the previous order against its partners, as a
// fraction of the molecules it exchanges: a track keeps its place unless partners carrying
// most of its exchange agree on another. A track without partners keeps its place.
constexpr double kInertia = 0.05;
constexpr double kInertiaFloor = 1e-3;
// What an anchor asks for beyond `pull` times the exchange: more than the inertia floor, so that
// a track exchanging with no one goes to its anchor.
constexpr double kAnchorFloor = 1e-2;

enum class State : std::uint8_t { Unplaced, Alive, Gone };

// Where a starting track goes: before column[gap] (gap == column size: at the bottom). The
// anchors (the anchored first), the barycentre and then the previous rank order the tracks that
// go into one gap.
struct Arrival {
    std::size_t gap = 0;
    std::uint32_t anchor = TrackOrderSweep::kNoAnchor;
    double barycentre = 0.0;
    std::uint32_t rank = 0;
    std::uint32_t track = 0;
};

// A place asked for in column coordinates: gap g is g, the track at index i is i + 0.5.
struct Ask {
    double at = 0.0;
    double weight = 0.0;
};

// The state of one pass: the column of tracks alive at the current frame, sorted by key, and
// every placed track's key; the order is the keys' order in the end.
class Column {
public:
    // `anchorRank` by track ID (shorter: no anchor), or null for none; must outlive the column.
    Column(std::size_t trackCount, std::vector<std::uint32_t> rank, std::uint32_t ranked,
           const std::vector<std::uint32_t>* anchorRank)
        : rank_(std::move(rank)), anchorRank_(anchorRank), state_(trackCount, State::Unplaced),
          position_(trackCount, 0), key_(trackCount, 0.0), aliveByRank_(ranked) {}

    const std::vector<double>& keys() const { return key_; }

    // Where a track asks to be seen from now: placed ones where they are (a gone one where it
    // would be now), the others where the previous order puts them among the column.
    double placeOf(std::uint32_t t) const {
        switch (state_[t]) {
        case State::Alive:
            return double(position_[t]) + 0.5;
        case State::Gone:
            return double(std::ranges::lower_bound(tracks_, key_[t], {},
                                                   [&](std::uint32_t c) { return key_[c]; }) -
                          tracks_.begin());
        case State::Unplaced:
            break;
        }
        return previousPlace(t);
    }
    double previousPlace(std::uint32_t t) const { return double(aliveByRank_.prefixSum(rank_[t])); }
    std::uint32_t anchorOf(std::uint32_t t) const {
        return anchorRank_ && t < anchorRank_->size() ? (*anchorRank_)[t]
                                                      : TrackOrderSweep::kNoAnchor;
    }
    // The gap after the alive track whose anchor comes last before that of `t` (anchored).
    double anchorPlace(std::uint32_t t) const {
        const auto next = anchored_.lower_bound({anchorOf(t), 0});
        return next == anchored_.begin() ? 0.0 : double(position_[std::prev(next)->second]) + 1.0;
    }
    std::size_t size() const { return tracks_.size(); }
    std::uint32_t rankOf(std::uint32_t t) const { return rank_[t]; }

    template <typename Ended> void removeEnded(const Ended& ended) {
        rebuilt_.clear();
        for (const std::uint32_t t : tracks_) {
            if (!ended(t)) {
                rebuilt_.push_back(t);
            } else {
                state_[t] = State::Gone;
                aliveByRank_.add(rank_[t], -1);
                anchored_.erase({anchorOf(t), t});
            }
        }
        tracks_.swap(rebuilt_);
        index();
    }

    // `arrivals` sorted by gap: each goes in before column[gap], with a key between its new
    // neighbours' keys: its previous rank where that fits.
    void insert(std::span<const Arrival> arrivals, std::span<const std::uint32_t> members) {
        rebuilt_.clear();
        std::size_t a = 0;
        for (std::size_t gap = 0; gap <= tracks_.size(); ++gap) {
            for (; a < arrivals.size() && arrivals[a].gap == gap; ++a) {
                const std::uint32_t t = arrivals[a].track;
                const auto low = [&] {
                    return rebuilt_.empty() ? -kInfinity : key_[rebuilt_.back()];
                };
                const auto high = [&] {
                    return gap < tracks_.size() ? key_[tracks_[gap]] : kInfinity;
                };
                key_[t] = keyBetween(low(), high(), t);
                if (std::isnan(key_[t])) {
                    renumber(members);
                    key_[t] = keyBetween(low(), high(), t);
                }
                state_[t] = State::Alive;
                aliveByRank_.add(rank_[t], 1);
                if (anchorOf(t) != TrackOrderSweep::kNoAnchor)
                    anchored_.emplace(anchorOf(t), t);
                rebuilt_.push_back(t);
            }
            if (gap < tracks_.size())
                rebuilt_.push_back(tracks_[gap]);
        }
        tracks_.swap(rebuilt_);
        index();
    }

private:
    void index() {
        for (std::size_t i = 0; i < tracks_.size(); ++i)
            position_[tracks_[i]] = std::uint32_t(i);
    }
    // A key above `low` and below `high` (infinite: no neighbour): the previous rank if it fits,
    // NaN when doubles leave no room.
    double keyBetween(double low, double high, std::uint32_t t) const {
        const double own = double(rank_[t]);
        if (own > low && own < high)
            return own;
        const double between = std::isinf(low)    ? high - 1.0
                               : std::isinf(high) ? low + 1.0
                                                  : low + (high - low) / 2.0;
        return between > low && between < high ? between : std::nan("");
    }
    // Every placed key renumbered 0, 1, ... in their order (equal keys, only ever a gone track's
    // and another's, by ID): room again between neighbours.
    void renumber(std::span<const std::uint32_t> members) {
        std::vector<std::uint32_t> placed;
        for (const std::uint32_t t : members)
            if (state_[t] != State::Unplaced)
                placed.push_back(t);
        std::ranges::stable_sort(placed, {}, [&](std::uint32_t t) { return key_[t]; });
        for (std::size_t i = 0; i < placed.size(); ++i)
            key_[placed[i]] = double(i);
    }

    std::vector<std::uint32_t> rank_; // in the previous order
    const std::vector<std::uint32_t>* anchorRank_;
    std::set<std::pair<std::uint32_t, std::uint32_t>> anchored_; // alive: (anchor rank, track)
    std::vector<State> state_;
    std::vector<std::uint32_t> position_; // in the column, while alive
    std::vector<double> key_;
    FenwickTree<std::int32_t> aliveByRank_; // the column's tracks by previous rank
    std::vector<std::uint32_t> tracks_, rebuilt_;
};

// The weighted median of `asks` as a gap: next to a track asked for, on the side of `own`.
std::size_t medianGap(std::vector<Ask>& asks, double own, std::size_t columnSize) {
    std::ranges::sort(asks, {}, &Ask::at);
    double total = 0.0;
    for (const Ask& ask : asks)
        total += ask.weight;
    double median = own, passed = 0.0;
    for (const Ask& ask : asks) {
        passed += ask.weight;
        if (passed >= total / 2.0) {
            median = ask.at;
            break;
        }
    }
    const double track = std::floor(median);
    const std::size_t gap =
        median == track ? std::size_t(median) : std::size_t(track) + (own <= track ? 0 : 1);
    return std::min(gap, columnSize);
}

} // namespace

TrackOrderSweep::TrackOrderSweep(const model::ClusterTracks& tracks,
                                 const std::vector<bool>& shownTracks,
                                 const TrackExchanges& exchanges, const Anchors* anchors)
    : exchanges_(exchanges), anchors_(anchors), lives_(tracks.trackCount()) {
    for (std::uint32_t id = 0; id < tracks.trackCount(); ++id) {
        const model::ClusterTrack track = tracks.track(id);
        if (id >= shownTracks.size() || !shownTracks[id] || track.sizes.empty())
            continue;
        members_.push_back(id);
        lives_[id] = {track.firstFrame, track.lastFrame()};
        frames_ = std::max(frames_, track.lastFrame() + 1);
    }
}

std::vector<std::uint32_t> TrackOrderSweep::run(Direction direction,
                                                std::span<const std::uint32_t> previousOrder,
                                                const model::ProgressToken& cancellation) const {
    const bool forward = direction == Direction::Forward;
    // Frames counted in the pass's direction: a track starts at its first frame going forward,
    // at its last going backward.
    const auto startOf = [&](std::uint32_t t) {
        return forward ? lives_[t].first : frames_ - 1 - lives_[t].last;
    };
    const auto endOf = [&](std::uint32_t t) {
        return forward ? lives_[t].last : frames_ - 1 - lives_[t].first;
    };

    std::vector<std::uint32_t> rank(lives_.size(), kNoRank);
    std::uint32_t ranked = 0;
    for (const std::uint32_t t : previousOrder)
        if (t < rank.size() && rank[t] == kNoRank)
            rank[t] = ranked++;
    for (const std::uint32_t t : members_)
        if (rank[t] == kNoRank)
            rank[t] = ranked++;
    std::vector<std::vector<std::uint32_t>> starting(frames_);
    for (const std::uint32_t t : members_)
        starting[startOf(t)].push_back(t);

    Column column(lives_.size(), std::move(rank), ranked, anchors_ ? &anchors_->rank : nullptr);
    std::vector<Arrival> arrivals;
    std::vector<Ask> asks;
    for (std::size_t frame = 0; frame < frames_; ++frame) {
        cancellation.throwIfCancelled();
        column.removeEnded([&](std::uint32_t t) { return endOf(t) < frame; });
        arrivals.clear();
        for (const std::uint32_t t : starting[frame]) {
            asks.clear();
            double molecules = 0.0, sum = 0.0;
            for (const TrackExchanges::Partner& partner : exchanges_.partners(t)) {
                asks.push_back({column.placeOf(partner.track), partner.molecules});
                molecules += partner.molecules;
                sum += partner.molecules * asks.back().at;
            }
            const double own = column.previousPlace(t);
            const double inertia = kInertia * molecules + kInertiaFloor;
            asks.push_back({own, inertia});
            double weight = molecules + inertia;
            sum += inertia * own;
            if (column.anchorOf(t) != kNoAnchor) {
                const double pull = anchors_->pull * molecules + kAnchorFloor;
                asks.push_back({column.anchorPlace(t), pull});
                weight += pull;
                sum += pull * asks.back().at;
            }
            arrivals.push_back({medianGap(asks, own, column.size()), column.anchorOf(t),
                                sum / weight, column.rankOf(t), t});
        }
        std::ranges::sort(arrivals, [](const Arrival& a, const Arrival& b) {
            if (a.gap != b.gap)
                return a.gap < b.gap;
            if (a.anchor != b.anchor)
                return a.anchor < b.anchor;
            return a.barycentre != b.barycentre ? a.barycentre < b.barycentre : a.rank < b.rank;
        });
        column.insert(arrivals, members_);
    }

    std::vector<std::uint32_t> order = members_;
    const std::vector<double>& key = column.keys();
    std::ranges::sort(order, [&](std::uint32_t a, std::uint32_t b) {
        return key[a] != key[b] ? key[a] < key[b] : a < b;
    });
    return order;
}

} // namespace coalesce::algorithms
