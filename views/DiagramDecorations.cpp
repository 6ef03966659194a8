#include "views/DiagramDecorations.h"

#include "model/DiagramLayout.h"
#include "views/DiagramStyle.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <functional>

namespace coalesce::views {
namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("coalesce::views::DiagramDecorations", text);
}

constexpr double kMinTickSpacingPixels = 64.0;
constexpr double kMargin = 8.0;
constexpr int kLabelPixels = 11;

QFont pixelFont(const QPainter& painter, int pixels, bool bold = false) {
    QFont font = painter.font();
    font.setPixelSize(pixels);
    font.setBold(bold);
    return font;
}

} // namespace

DiagramDecorations::DiagramDecorations(const DiagramTransform& transform,
                                       const std::vector<std::int64_t>& timesteps,
                                       std::size_t frameCount)
    : transform_(transform), timesteps_(timesteps), frameCount_(frameCount) {}

DiagramDecorations::Layout
DiagramDecorations::layout(QSizeF size, const std::vector<std::int64_t>& timesteps, bool legend) {
    const double legendHeight = legend ? kLegendHeight : 0.0;
    const double axis = axisHeight(timesteps);
    Layout out;
    out.plot = QRectF(kMargin, kMargin, std::max(1.0, size.width() - 2 * kMargin),
                      std::max(1.0, size.height() - kMargin - axis - legendHeight));
    out.axis = QRectF(0.0, out.plot.bottom(), size.width(), axis);
    if (legend)
        out.legend = QRectF(0.0, out.axis.bottom(), size.width(), legendHeight);
    return out;
}

double DiagramDecorations::tickStep() const {
    const double wanted = kMinTickSpacingPixels / transform_.scaleX();
    for (double decade = 1.0;; decade *= 10.0)
        for (const double factor : {1.0, 2.0, 5.0})
            if (factor * decade >= wanted)
                return factor * decade;
}

void DiagramDecorations::paintBackground(QPainter& painter, const QRectF& region) const {
    painter.save();
    painter.fillRect(region, DiagramStyle::kBackground);
    painter.setClipRect(region & transform_.plot, Qt::IntersectClip);
    painter.setPen(QPen(DiagramStyle::kGrid, 1.0));
    const double step = tickStep();
    const double first = std::ceil(transform_.diagramX(region.left()) / step) * step;
    for (double f = first; f <= transform_.diagramX(region.right()); f += step) {
        // On pixel centres: one crisp pixel wide, and the same in every strip.
        const double x = std::floor(transform_.pixelX(f)) + 0.5;
        painter.drawLine(QPointF(x, transform_.plot.top()), QPointF(x, transform_.plot.bottom()));
    }
    painter.restore();
}

void DiagramDecorations::paintTimeAxis(QPainter& painter, const QRectF& axis) const {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.fillRect(axis, DiagramStyle::kBackground);
    painter.setPen(QPen(DiagramStyle::kAxis, 1.0));
    painter.drawLine(QPointF(axis.left(), axis.top() + 0.5),
                     QPointF(axis.right(), axis.top() + 0.5));
    const QFont font = pixelFont(painter, kLabelPixels);
    const QFont small = pixelFont(painter, kLabelPixels - 1);
    const QFont bold = pixelFont(painter, kLabelPixels, true);
    // The axis title at the right end; tick labels stay clear of it and of the left edge.
    const QString title = timesteps_.empty() ? tr("frame") : tr("frame / step");
    const double titleWidth = QFontMetricsF(bold).horizontalAdvance(title) + 8.0;
    const QRectF titleRect(axis.right() - titleWidth, axis.top() + 6.0, titleWidth,
                           kLabelPixels + 3.0);
    const auto fits = [&](double x, const QString& text, const QFont& f) {
        const double half = QFontMetricsF(f).horizontalAdvance(text) / 2.0 + 2.0;
        return x - half >= axis.left() && x + half <= titleRect.left();
    };
    const double step = tickStep();
    const double last = double(frameCount_) - 1.0;
    const double first = std::max(0.0, std::ceil(transform_.viewport.firstFrame / step) * step);
    painter.setClipRect(axis);
    for (double f = first; f <= std::min(transform_.viewport.lastFrame, last); f += step) {
        const double x = std::floor(transform_.pixelX(f)) + 0.5;
        painter.setPen(QPen(DiagramStyle::kAxis, 1.0));
        painter.drawLine(QPointF(x, axis.top()), QPointF(x, axis.top() + 5.0));
        const QRectF label(x - 60.0, axis.top() + 6.0, 120.0, kLabelPixels + 3.0);
        const QString frame = QString::number(qint64(f));
        if (fits(x, frame, font)) {
            painter.setFont(font);
            painter.drawText(label, Qt::AlignHCenter | Qt::AlignTop, frame);
        }
        if (!timesteps_.empty() && std::size_t(f) < timesteps_.size()) {
            const QString timestep = QString::number(timesteps_[std::size_t(f)]);
            if (!fits(x, timestep, small))
                continue;
            painter.setFont(small);
            painter.setPen(DiagramStyle::kAxis.lighter(140));
            painter.drawText(label.translated(0.0, kLabelPixels + 2.0),
                             Qt::AlignHCenter | Qt::AlignTop, timestep);
        }
    }
    painter.setFont(bold);
    painter.setPen(DiagramStyle::kAxis);
    painter.drawText(titleRect, Qt::AlignCenter, title);
    painter.restore();
}

void DiagramDecorations::paintLegend(QPainter& painter, const QRectF& strip,
                                     std::uint32_t largestSize) const {
    painter.save();
    painter.fillRect(strip, DiagramStyle::kBackground);
    painter.setClipRect(strip);
    painter.setRenderHint(QPainter::Antialiasing, true);
    const QFont font = pixelFont(painter, kLabelPixels);
    const QFont bold = pixelFont(painter, kLabelPixels, true);
    constexpr double kSwatch = 22.0, kGap = 5.0, kSpacing = 14.0;
    const double cy = strip.center().y();
    double x = strip.left() + kMargin;
    // Left to right while there is room: first the thickness, then what the marks mean.
    const auto text = [&](const QString& words, const QFont& f) {
        const double width = QFontMetricsF(f).horizontalAdvance(words);
        if (x + width > strip.right() - kMargin)
            return false;
        painter.setFont(f);
        painter.setPen(DiagramStyle::kLine);
        painter.drawText(QRectF(x, strip.top(), width + 1.0, strip.height()),
                         Qt::AlignLeft | Qt::AlignVCenter, words);
        x += width + kSpacing;
        return true;
    };
    const auto entry = [&](const QString& words, const std::function<void(const QRectF&)>& swatch) {
        const double width = kSwatch + kGap + QFontMetricsF(font).horizontalAdvance(words);
        if (x + width > strip.right() - kMargin)
            return false;
        painter.save();
        swatch(QRectF(x, cy - 7.0, kSwatch, 14.0));
        painter.restore();
        x += kSwatch + kGap;
        return text(words, font);
    };
    bool room = text(tr("Thickness = √size"), bold);
    for (std::uint32_t size = 1; room && size <= std::max(largestSize, 1u); size *= 10) {
        const double pixels = model::diagramThickness(size) * transform_.scaleY();
        const QString count = QString::number(size);
        // A sample the strip can hold is drawn; a thicker one is told in pixels.
        room =
            pixels <= 14.0
                ? entry(count,
                        [&painter, pixels](const QRectF& r) {
                            const double h = std::max(1.0, pixels);
                            painter.fillRect(QRectF(r.left(), r.center().y() - h / 2, r.width(), h),
                                             DiagramStyle::kLine);
                        })
                : text(tr("%1: %2 px").arg(count).arg(qRound(pixels)), font);
    }
    room = room && entry(tr("flow group (colour: track pair)"), [&painter](const QRectF& r) {
               QLinearGradient gradient(r.topLeft(), r.topRight());
               gradient.setColorAt(0.0, DiagramStyle::pairColour(1, 2));
               gradient.setColorAt(1.0, DiagramStyle::pairColour(3, 7));
               painter.setOpacity(DiagramStyle::kBandOpacity + 0.2);
               painter.fillRect(r.adjusted(0, 3, 0, -3), gradient);
           });
    room = room && entry(tr("selected"), [&painter](const QRectF& r) {
               painter.fillRect(r.adjusted(0, 3, 0, -3), DiagramStyle::kSelected);
           });
    room = room && entry(tr("merge · split"), [&painter](const QRectF& r) {
               const double y = r.center().y();
               painter.fillRect(QRectF(r.left(), y - 1.5, r.width(), 3.0), DiagramStyle::kLine);
               painter.setPen(QPen(DiagramStyle::kLine, 1.2));
               painter.setBrush(DiagramStyle::kMark);
               painter.drawEllipse(QPointF(r.left() + 5.0, y), 3.0, 3.0);
               painter.drawRect(QRectF(r.right() - 8.0, y - 3.0, 6.0, 6.0));
           });
    room = room && entry(tr("round end: to / from vapour"), [&painter](const QRectF& r) {
               const QRectF bar = r.adjusted(2.0, 2.0, 0.0, -2.0);
               QPainterPath path;
               path.moveTo(bar.right(), bar.top());
               path.lineTo(bar.left() + bar.height() / 2, bar.top());
               path.arcTo(QRectF(bar.left(), bar.top(), bar.height(), bar.height()), 90.0, 180.0);
               path.lineTo(bar.right(), bar.bottom());
               path.closeSubpath();
               painter.setPen(Qt::NoPen);
               painter.setBrush(DiagramStyle::kLine);
               painter.drawPath(path);
           });
    room =
        room && entry(tr("evaporation · condensation"), [&painter](const QRectF& r) {
            const double y = r.center().y();
            painter.fillRect(QRectF(r.left(), y - 1.5, r.width(), 3.0), DiagramStyle::kLine);
            painter.setPen(QPen(DiagramStyle::kEvaporation, 1.5, Qt::SolidLine, Qt::RoundCap));
            painter.drawLine(QPointF(r.left() + 3.0, y - 2.0), QPointF(r.left() + 8.0, y - 7.0));
            painter.setPen(QPen(DiagramStyle::kCondensation, 1.5, Qt::SolidLine, Qt::RoundCap));
            painter.drawLine(QPointF(r.right() - 8.0, y + 7.0), QPointF(r.right() - 3.0, y + 2.0));
        });
    painter.restore();
}

void DiagramDecorations::paintTimeCursor(QPainter& painter, const QRectF& axis, std::size_t frame,
                                         bool tab) const {
    const double x = transform_.pixelX(double(frame));
    if (x < transform_.plot.left() - 1.0 || x > transform_.plot.right() + 1.0)
        return;
    painter.save();
    // Two whole pixels wide: crisp, and the same colour at every pixel it covers.
    const double left = std::round(x) - 1.0;
    painter.fillRect(QRectF(left, transform_.plot.top(), 2.0, axis.top() - transform_.plot.top()),
                     DiagramStyle::kTimeCursor);
    if (!tab) {
        painter.restore();
        return;
    }
    painter.setRenderHint(QPainter::Antialiasing, true);
    // A tab on the axis with the frame number.
    painter.setFont(pixelFont(painter, kLabelPixels, true));
    const QString text = QString::number(frame);
    const double width = QFontMetricsF(painter.font()).horizontalAdvance(text) + 10.0;
    const QRectF mark(x - width / 2, axis.top() + 4.0, width, kLabelPixels + 6.0);
    painter.setPen(Qt::NoPen);
    painter.setBrush(DiagramStyle::kTimeCursor);
    painter.drawRoundedRect(mark, 3.0, 3.0);
    painter.setPen(Qt::white);
    painter.drawText(mark, Qt::AlignCenter, text);
    painter.restore();
}

} // namespace coalesce::views
