#include "views/DiagramRasteriser.h"

#include "views/DiagramStyle.h"

#include <algorithm>
#include <cmath>

namespace coalesce::views {
namespace {

// The least ink a line or band thinner than a pixel leaves per pixel it crosses: without it
// a dimer's line a tenth of a pixel thick would be invisible, and so would whole regions of a
// zoomed-out diagram.
constexpr double kMinLineInk = 0.35;
constexpr double kMinBandInk = 0.2;
// Opacity from ink: 1 − exp(−k·ink). For bands k makes one band of DiagramStyle::kBandOpacity
// ink exactly that opaque; lines are nearly opaque at one full pixel.
const double kBandDensity =
    -std::log(1.0 - DiagramStyle::kBandOpacity) / DiagramStyle::kBandOpacity;
constexpr double kLineDensity = 4.0;

// Opacity 1 − exp(−x) from a table: the image() loop evaluates it twice per pixel.
class OpacityTable {
public:
    OpacityTable() {
        for (int i = 0; i <= kSteps; ++i)
            values_[i] = float(1.0 - std::exp(-kRange * i / kSteps));
    }
    float operator()(float x) const {
        const float at = x * (kSteps / kRange);
        if (at >= float(kSteps))
            return values_[kSteps];
        const int i = int(at);
        return values_[i] + (values_[i + 1] - values_[i]) * (at - float(i));
    }

private:
    static constexpr int kSteps = 1024;
    static constexpr float kRange = 12.0f;
    float values_[kSteps + 1];
};

// Overlap of [a0, a1] with the pixel [i, i + 1].
double overlap(double a0, double a1, int i) {
    return std::max(0.0, std::min(a1, double(i + 1)) - std::max(a0, double(i)));
}

} // namespace

DiagramRasteriser::DiagramRasteriser(const QRect& region)
    : region_(region), width_(std::max(region.width(), 0)), height_(std::max(region.height(), 0)),
      tilesX_((width_ + kTile - 1) / kTile), tilesY_((height_ + kTile - 1) / kTile),
      scratch_([]() -> Scratch& {
          thread_local Scratch scratch;
          return scratch;
      }()) {
    Q_ASSERT(!scratch_.inUse);
    scratch_.inUse = true;
    clear();
}

DiagramRasteriser::~DiagramRasteriser() {
    scratch_.inUse = false;
}

void DiagramRasteriser::clear() {
    Scratch& s = scratch_;
    const std::size_t pixels = std::size_t(tilesX_) * tilesY_ * kTilePixels;
    if (s.width != width_ || s.height != height_) {
        s.bands.assign(pixels * kBandChannels, 0.0f);
        s.lines.assign(pixels, 0.0f);
        s.dirty.assign(std::size_t(tilesX_) * tilesY_, 0);
        s.width = width_;
        s.height = height_;
        return;
    }
    for (std::size_t tile = 0; tile < s.dirty.size(); ++tile) {
        if (!s.dirty[tile])
            continue;
        s.dirty[tile] = 0;
        std::fill_n(s.bands.begin() + std::ptrdiff_t(tile * kTilePixels * kBandChannels),
                    kTilePixels * kBandChannels, 0.0f);
        std::fill_n(s.lines.begin() + std::ptrdiff_t(tile * kTilePixels), kTilePixels, 0.0f);
    }
}

void DiagramRasteriser::addLine(const EvolutionDiagramScene& scene,
                                const EvolutionDiagramScene::Line& line,
                                const DiagramTransform& transform, double weight) {
    const double left = region_.left();
    const double yc = transform.pixelY(line.centre) - region_.top();
    // Runs of frames with one thickness are one box.
    std::uint32_t runStart = line.firstFrame;
    for (std::uint32_t frame = line.firstFrame; frame <= line.lastFrame(); ++frame) {
        const float half = scene.halfThickness(line, frame);
        if (frame < line.lastFrame() && scene.halfThickness(line, frame + 1) == half)
            continue;
        const double x0 = transform.pixelX(runStart - 0.5) - left;
        const double x1 = transform.pixelX(frame + 0.5) - left;
        runStart = frame + 1;
        if (x1 < 0.0 || x0 > width_)
            continue;
        const double h = half * transform.scaleY();
        if (2.0 * h >= 1.0)
            addLineBox(x0, x1, yc - h, yc + h, weight);
        else
            // A stand-in for several thin lines is at most as dark as one full line.
            addLineBox(x0, x1, yc - 0.5, yc + 0.5,
                       std::min(1.0, weight * std::max(2.0 * h, kMinLineInk)));
    }
}

void DiagramRasteriser::addLineBox(double x0, double x1, double y0, double y1, double ink) {
    x0 = std::max(x0, 0.0);
    x1 = std::min(x1, double(width_));
    y0 = std::max(y0, 0.0);
    y1 = std::min(y1, double(height_));
    if (x0 >= x1 || y0 >= y1)
        return;
    empty_ = false;
    const int c0 = int(x0), c1 = std::min(int(std::ceil(x1)), width_);
    const int r0 = int(y0), r1 = std::min(int(std::ceil(y1)), height_);
    for (int r = r0; r < r1; ++r) {
        const double rowInk = ink * overlap(y0, y1, r);
        // Along the row tile by tile; only the end columns are partly covered.
        for (int tx = c0 / kTile; tx <= (c1 - 1) / kTile; ++tx) {
            touch(tx, r / kTile);
            const int from = std::max(c0, tx * kTile), to = std::min(c1, (tx + 1) * kTile);
            float* pixel =
                &scratch_.lines[tileStart(tx, r / kTile) + (r % kTile) * kTile + from % kTile];
            for (int c = from; c < to; ++c, ++pixel)
                *pixel += float(rowInk * (c == c0 || c == c1 - 1 ? overlap(x0, x1, c) : 1.0));
        }
    }
}

void DiagramRasteriser::addBand(const EvolutionDiagramScene::Band& band,
                                const DiagramTransform& transform, QRgb colour, double opacity) {
    const double left = region_.left(), top = region_.top();
    const double X0 = transform.pixelX(band.x0) - left, X1 = transform.pixelX(band.x1) - left;
    if (X1 < 0.0 || X0 > width_ || X1 <= X0)
        return;
    const double Y0 = transform.pixelY(band.y0) - top, DY = transform.pixelY(band.y1) - top - Y0;
    const double h = band.half * transform.scaleY();
    // Ink per pixel of length where the band runs level, and the half height it spans.
    const double area = 2.0 * h >= 1.0 ? 2.0 * h : std::max(2.0 * h, kMinBandInk);
    const double spread = std::max(h, 0.5);
    const float r = float(qRed(colour)), g = float(qGreen(colour)), b = float(qBlue(colour));
    const double invLength = 1.0 / (X1 - X0);
    const auto centreAt = [&](double x) {
        return Y0 + DY * EvolutionDiagramScene::bandShape((x - X0) * invLength);
    };
    const int c0 = std::max(0, int(std::floor(X0)));
    const int c1 = std::min(width_, int(std::ceil(X1)));
    double yb = centreAt(std::max(X0, double(c0)));
    for (int c = c0; c < c1; ++c) {
        const double xa = std::max(X0, double(c)), xb = std::min(X1, double(c + 1));
        const double ya = yb;
        yb = centreAt(xb);
        const double lo = std::min(ya, yb) - spread, hi = std::max(ya, yb) + spread;
        const int r0 = std::max(0, int(std::floor(lo)));
        const int r1 = std::min(height_, int(std::ceil(hi)));
        if (r0 >= r1 || xb <= xa)
            continue;
        // The band's area in this column spread over the rows it passes, but never fainter
        // than a hairline where it runs steeply.
        // A stand-in for several thin bands is at most as strong as one full band.
        const double density =
            std::min(opacity * std::max(area / (hi - lo), std::min(area, kMinBandInk)),
                     DiagramStyle::kBandOpacity) *
            (xb - xa);
        empty_ = false;
        // Down the column tile by tile; only the end rows are partly covered.
        for (int ty = r0 / kTile; ty <= (r1 - 1) / kTile; ++ty) {
            touch(c / kTile, ty);
            const int from = std::max(r0, ty * kTile), to = std::min(r1, (ty + 1) * kTile);
            float* pixel =
                &scratch_.bands[(tileStart(c / kTile, ty) + (c % kTile) * kTile + from % kTile) *
                                kBandChannels];
            for (int row = from; row < to; ++row, pixel += kBandChannels) {
                const auto w =
                    float(row == r0 || row == r1 - 1 ? density * overlap(lo, hi, row) : density);
                pixel[kRed] += r * w;
                pixel[kGreen] += g * w;
                pixel[kBlue] += b * w;
                pixel[kInk] += w;
            }
        }
    }
}

const QImage& DiagramRasteriser::image() {
    static const OpacityTable opacity;
    QImage& output = scratch_.output;
    // Reused unless someone still holds the last one.
    if (output.size() != QSize(width_, height_) || !output.isDetached())
        output = QImage(width_, height_, QImage::Format_ARGB32_Premultiplied);
    output.fill(Qt::transparent);
    const auto bandDensity = float(kBandDensity), lineDensity = float(kLineDensity);
    const QColor line = DiagramStyle::kLine;
    const float lineRgb[3] = {float(line.red()), float(line.green()), float(line.blue())};
    const std::vector<float>& bands = scratch_.bands;
    const std::vector<float>& lines = scratch_.lines;
    // Only the tiles written.
    for (int ty = 0; ty < tilesY_; ++ty)
        for (int tx = 0; tx < tilesX_; ++tx) {
            if (!scratch_.dirty[std::size_t(ty) * tilesX_ + tx])
                continue;
            const float* tileBands = &bands[tileStart(tx, ty) * kBandChannels];
            const float* tileLines = &lines[tileStart(tx, ty)];
            const int x0 = tx * kTile, x1 = std::min(x0 + kTile, width_);
            for (int y = ty * kTile; y < std::min((ty + 1) * kTile, height_); ++y) {
                auto* out = reinterpret_cast<QRgb*>(output.scanLine(y));
                const float* ink = tileLines + (y % kTile) * kTile - x0;
                for (int x = x0; x < x1; ++x) {
                    const float* band = tileBands + ((x - x0) * kTile + y % kTile) * kBandChannels;
                    const float bandInk = band[kInk], lineInk = ink[x];
                    if (bandInk <= 0.0f && lineInk <= 0.0f)
                        continue;
                    const float bandAlpha = opacity(bandDensity * bandInk);
                    const float lineAlpha = opacity(lineDensity * lineInk);
                    // Lines over bands, premultiplied; the bands' colour is their ink-weighted
                    // mean.
                    const float under =
                        bandInk > 0.0f ? bandAlpha * (1.0f - lineAlpha) / bandInk : 0.0f;
                    const int alpha =
                        int(255.0f * (lineAlpha + bandAlpha * (1.0f - lineAlpha)) + 0.5f);
                    // Premultiplied: no channel above alpha, also after rounding.
                    const auto channel = [&](int c) {
                        return std::min(alpha,
                                        int(lineRgb[c] * lineAlpha + band[c] * under + 0.5f));
                    };
                    out[x] = qRgba(channel(kRed), channel(kGreen), channel(kBlue), alpha);
                }
            }
        }
    return output;
}

} // namespace coalesce::views
