#pragma once
// The evolution diagram's geometry (ARCHITECTURE.md §7) in diagram coordinates — x in frames,
// y in diagram units (model::DiagramLayout) — for one run: each shown track's line with its
// thickness per frame, each shown flow group's Bézier band, the vapour exchange per line and
// frame, merge and split marks, and a spatial index for culling and hit tests. Qt Gui value
// types only, no widgets. Built once (about a second at 10^6 groups: off the GUI thread),
// immutable afterwards and thread-safe to share; keeps the tracks and groups it shows alive.

#include "model/DiagramLayout.h"
#include "model/data/ClusterTracks.h"
#include "model/data/FlowGroups.h"
#include "views/DiagramSpatialIndex.h"

#include <QPointF>
#include <QRectF>
#include <QRgb>
#include <QSizeF>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace coalesce::views {

class EvolutionDiagramScene {
public:
    struct Input {
        std::shared_ptr<const model::ClusterTracks> tracks; // null: none
        std::shared_ptr<const model::FlowGroups> groups;    // null: none
        std::vector<std::uint32_t> shownGroups;             // indices into *groups (DiagramFilter)
        model::DiagramLayout layout;         // placed: the user's moved lines applied
        std::vector<std::int64_t> timesteps; // per frame, for the time axis; may be empty
    };

    static constexpr std::uint32_t kNoTrack = 0xffffffffu;

    // How a line begins or ends: a round end is an exchange with the vapour, a flat one with
    // another track or the edge of the run.
    enum class LineEnd : std::uint8_t {
        Open,   // at the run's first or last frame, or no event says
        Vapour, // born from the vapour / dies into it
        Track,  // split off another track / merged into one (partner)
    };

    // A shown track. It spans x in [firstFrame - 0.5, lastFrame + 0.5]; its thickness is
    // diagramThickness(size) at each frame centre, linear in between, flat in the end halves.
    struct Line {
        std::uint32_t track = 0;
        std::uint32_t firstFrame = 0;
        std::uint32_t frames = 0;
        std::uint32_t offset = 0; // of its first frame in the per line-frame arrays
        float centre = 0.0f;
        float maxHalf = 0.0f; // half the thickness of its thickest point
        LineEnd start = LineEnd::Open;
        LineEnd end = LineEnd::Open;
        std::uint32_t startPartner = kNoTrack;
        std::uint32_t endPartner = kNoTrack;
        std::uint32_t merges = 0; // other tracks that merged into it
        std::uint32_t splits = 0; // tracks that split off it

        std::uint32_t lastFrame() const { return firstFrame + frames - 1; }
        double left() const { return firstFrame - 0.5; }
        double right() const { return lastFrame() + 0.5; }
    };

    // A shown flow group from (x0 = t_e, y0 = centre of e) to (x1 = t_v, y1 = centre of v):
    // its centre is y0 + (y1 - y0) · s(u), u = (x - x0) / (x1 - x0), s(u) = 3u² − 2u³ — the
    // cubic Bézier with horizontal tangents and control points at a third and two thirds of
    // the way (bandShape()); its vertical thickness is diagramThickness(count) throughout.
    struct Band {
        std::uint32_t group = 0; // index into groups()
        std::uint32_t from = 0;  // track IDs
        std::uint32_t to = 0;
        float x0 = 0.0f, y0 = 0.0f, x1 = 0.0f, y1 = 0.0f;
        float half = 0.0f;
        QRgb colour = 0; // DiagramStyle::pairColour
    };

    // Where another shown track merged into a line (at the frame after) or split off it (at
    // the frame before); events with tracks the filter hides leave no mark.
    struct Mark {
        enum class Kind : std::uint8_t { Merge, Split };
        Kind kind = Kind::Merge;
        std::uint32_t line = 0;
        std::uint32_t frame = 0;
    };

    enum class ItemKind : std::uint8_t { Line, Band };
    struct Item {
        ItemKind kind = ItemKind::Line;
        std::uint32_t index = 0; // into lines() or bands()
        bool operator==(const Item&) const = default;
    };

    // An empty scene (no run).
    EvolutionDiagramScene();
    // Tracks the layout does not show, groups between tracks it does not show and group
    // indices out of range are left out.
    explicit EvolutionDiagramScene(Input input);

    // In track ID order, drawn in that order over the bands.
    std::span<const Line> lines() const { return lines_; }
    // In group index order, drawn in that order.
    std::span<const Band> bands() const { return bands_; }
    std::span<const Mark> marks() const { return marks_; }

    // Half the thickness of `line` at the centre of `frame` (within its span).
    float halfThickness(const Line& line, std::size_t frame) const {
        return halfThickness_[line.offset + (frame - line.firstFrame)];
    }
    // Half the thickness as drawn at x (clamped into the line's span).
    double halfThicknessAt(const Line& line, double x) const;
    // The largest half thickness over [x0, x1] ∩ the line's span.
    double maxHalfThicknessOver(const Line& line, double x0, double x1) const;
    std::uint32_t sizeAt(const Line& line, std::size_t frame) const;
    // Molecules that left `line` for the vapour after `frame` / joined it from the vapour at it.
    std::uint32_t evaporated(const Line& line, std::size_t frame) const {
        return evaporated_[line.offset + (frame - line.firstFrame)];
    }
    std::uint32_t condensed(const Line& line, std::size_t frame) const {
        return condensed_[line.offset + (frame - line.firstFrame)];
    }
    static double bandShape(double u) { return u * u * (3.0 - 2.0 * u); }
    static double bandCentreAt(const Band& band, double x);

    // x over every frame's cell, y over the layout's height; an empty scene has no extent.
    QRectF bounds() const { return bounds_; }
    std::size_t frameCount() const { return frameCount_; }
    const std::vector<std::int64_t>& timesteps() const { return timesteps_; }
    // The largest cluster among the shown lines (for the legend).
    std::uint32_t maxSize() const { return maxSize_; }
    // Half the thickness of the thickest line and band: when these are thinner than a pixel,
    // so is every item (the level of detail skips its per-item tests).
    double maxLineHalf() const { return model::diagramThickness(maxSize_) / 2.0; }
    double maxBandHalf() const { return maxBandHalf_; }
    const model::ClusterTracks& tracks() const { return *tracks_; }
    const model::FlowGroups& groups() const { return *groups_; }

    std::optional<std::uint32_t> lineOfTrack(std::uint32_t track) const;
    std::optional<std::uint32_t> bandOfGroup(std::uint32_t group) const;

    // The item under `at`: of those it lies inside, the topmost (lines over bands, later over
    // earlier); else the nearest one within `tolerance` (half-widths of the pick box in x and
    // y, in diagram units: the pick radius in pixels through the current zoom). Exact shapes,
    // whatever is drawn at the current level of detail.
    std::optional<Item> hitTest(QPointF at, QSizeF tolerance) const;
    // Track IDs of the lines whose outline meets `rect`, ascending.
    std::vector<std::uint32_t> tracksIn(const QRectF& rect) const;
    // Culling: the lines and bands to draw in `rect`, ascending: every one whose shape meets
    // it, none whose bounding box misses it.
    struct Visible {
        std::vector<std::uint32_t> lines;
        std::vector<std::uint32_t> bands;
    };
    Visible itemsIn(const QRectF& rect) const;

    QRectF boundingBox(const Line& line) const;
    QRectF boundingBox(const Band& band) const;

private:
    void buildLines(const model::DiagramLayout& layout);
    void buildBands(const std::vector<std::uint32_t>& shownGroups);
    void buildEvents();
    void buildIndex();
    void buildBoxes();
    // Index candidates around a box: visit(Item) once per column the item was indexed in.
    template <typename Visit> void candidates(const QRectF& box, Visit&& visit) const;

    std::shared_ptr<const model::ClusterTracks> tracks_;
    std::shared_ptr<const model::FlowGroups> groups_;
    std::vector<std::int64_t> timesteps_;
    std::size_t frameCount_ = 0;
    std::vector<Line> lines_;
    std::vector<Band> bands_;
    std::vector<Mark> marks_;
    std::vector<float> halfThickness_; // per line-frame
    std::vector<std::uint32_t> evaporated_;
    std::vector<std::uint32_t> condensed_;
    std::vector<std::uint32_t> lineOfTrack_; // by track ID; kNoTrack when not shown
    QRectF bounds_;
    std::uint32_t maxSize_ = 0;
    double maxBandHalf_ = 0.0;
    DiagramSpatialIndex index_;
    // Bounding boxes in compact floats: culling a zoomed-out view tests every item, and
    // streaming these is several times faster than streaming the items.
    struct Box {
        float left, top, right, bottom;
    };
    std::vector<Box> lineBoxes_;
    std::vector<Box> bandBoxes_;
};

} // namespace coalesce::views
