#include "views/DiagramDecorations.h"

#include "model/DiagramLayout.h"
#include "views/DiagramStyle.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace coalesce::views {
namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("coalesce::views::DiagramDecorations", text);
}

constexpr double kMinTickSpacingPixels = 64.0;
constexpr double kMargin = 8.0;
constexpr int kLabelPixels = 11;
// Legend samples thicker than this would cover the diagram.
constexpr double kMaxSamplePixels = 34.0;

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

QRectF DiagramDecorations::plotRect(QSizeF size, const std::vector<std::int64_t>& timesteps) {
    return QRectF(kMargin, kMargin, std::max(1.0, size.width() - 2 * kMargin),
                  std::max(1.0, size.height() - kMargin - axisHeight(timesteps)));
}

QRectF DiagramDecorations::axisRect(QSizeF size, const std::vector<std::int64_t>& timesteps) {
    const QRectF plot = plotRect(size, timesteps);
    return QRectF(0.0, plot.bottom(), size.width(), std::max(0.0, size.height() - plot.bottom()));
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
    const double step = tickStep();
    const double last = double(frameCount_) - 1.0;
    const double first = std::max(0.0, std::ceil(transform_.viewport.firstFrame / step) * step);
    painter.setClipRect(axis);
    for (double f = first; f <= std::min(transform_.viewport.lastFrame, last); f += step) {
        const double x = std::floor(transform_.pixelX(f)) + 0.5;
        painter.setPen(QPen(DiagramStyle::kAxis, 1.0));
        painter.drawLine(QPointF(x, axis.top()), QPointF(x, axis.top() + 5.0));
        painter.setFont(font);
        const QRectF label(x - 40.0, axis.top() + 6.0, 80.0, kLabelPixels + 3.0);
        painter.drawText(label, Qt::AlignHCenter | Qt::AlignTop, QString::number(qint64(f)));
        if (!timesteps_.empty() && std::size_t(f) < timesteps_.size()) {
            painter.setFont(small);
            painter.setPen(DiagramStyle::kAxis.lighter(140));
            painter.drawText(label.translated(0.0, kLabelPixels + 2.0),
                             Qt::AlignHCenter | Qt::AlignTop,
                             QString::number(timesteps_[std::size_t(f)]));
        }
    }
    // Axis titles at the right end, over the ticks there.
    painter.setFont(pixelFont(painter, kLabelPixels, true));
    const QString title = timesteps_.empty() ? tr("frame") : tr("frame / step");
    const double width = QFontMetricsF(painter.font()).horizontalAdvance(title) + 8.0;
    const QRectF titleRect(axis.right() - width, axis.top() + 6.0, width, kLabelPixels + 3.0);
    painter.fillRect(titleRect, DiagramStyle::kBackground);
    painter.setPen(DiagramStyle::kAxis);
    painter.drawText(titleRect, Qt::AlignCenter, title);
    painter.restore();
}

void DiagramDecorations::paintLegend(QPainter& painter, std::uint32_t largestSize) const {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    const QFont font = pixelFont(painter, kLabelPixels);
    const QFontMetricsF metrics(font);
    const double row = kLabelPixels + 7.0, swatch = 30.0, pad = 8.0;

    std::vector<std::uint32_t> samples;
    for (std::uint32_t size = 1; size <= std::max(largestSize, 1u); size *= 10)
        if (model::diagramThickness(size) * transform_.scaleY() <= kMaxSamplePixels)
            samples.push_back(size);
    if (samples.size() > 4)
        samples.erase(samples.begin(), samples.end() - 4);
    const auto sampleHeight = [&](std::uint32_t size) {
        return std::max(1.0, model::diagramThickness(size) * transform_.scaleY());
    };
    double samplesHeight = 0.0;
    for (const std::uint32_t size : samples)
        samplesHeight += std::max(row, sampleHeight(size) + 6.0);

    const QStringList keys = {tr("flow group (colour: track pair)"), tr("selected"),
                              tr("merge · split"), tr("round end: from / to vapour"),
                              tr("evaporation · condensation")};
    const QString title = tr("Line thickness = √ size");
    double textWidth =
        QFontMetricsF(pixelFont(painter, kLabelPixels, true)).horizontalAdvance(title);
    for (const QString& key : keys)
        textWidth = std::max(textWidth, swatch + 6.0 + metrics.horizontalAdvance(key));
    const double width = textWidth + 2 * pad;
    const double height = pad + row + samplesHeight + 4.0 + keys.size() * row + pad;
    const QRectF box(transform_.plot.right() - width - 10.0, transform_.plot.top() + 10.0, width,
                     height);
    painter.setPen(QPen(DiagramStyle::kGrid.darker(115), 1.0));
    painter.setBrush(QColor(255, 255, 255, 230));
    painter.drawRoundedRect(box, 4.0, 4.0);

    double y = box.top() + pad;
    const double x = box.left() + pad;
    painter.setFont(pixelFont(painter, kLabelPixels, true));
    painter.setPen(DiagramStyle::kLine);
    painter.drawText(QRectF(x, y, textWidth, row), Qt::AlignLeft | Qt::AlignVCenter, title);
    y += row;
    painter.setFont(font);
    for (const std::uint32_t size : samples) {
        const double h = sampleHeight(size), slot = std::max(row, h + 6.0);
        painter.fillRect(QRectF(x, y + (slot - h) / 2, swatch, h), DiagramStyle::kLine);
        painter.setPen(DiagramStyle::kLine);
        painter.drawText(QRectF(x + swatch + 6.0, y, textWidth, slot),
                         Qt::AlignLeft | Qt::AlignVCenter,
                         size == 1 ? tr("1 particle") : tr("%1 particles").arg(size));
        y += slot;
    }
    y += 4.0;
    const auto keyRow = [&](const QString& text, const auto& drawSwatch) {
        const QRectF swatchRect(x, y + 3.0, swatch, row - 6.0);
        drawSwatch(swatchRect);
        painter.setPen(DiagramStyle::kLine);
        painter.setBrush(Qt::NoBrush);
        painter.drawText(QRectF(x + swatch + 6.0, y, textWidth, row),
                         Qt::AlignLeft | Qt::AlignVCenter, text);
        y += row;
    };
    keyRow(keys[0], [&](const QRectF& r) {
        QLinearGradient gradient(r.topLeft(), r.topRight());
        gradient.setColorAt(0.0, DiagramStyle::pairColour(1, 2));
        gradient.setColorAt(1.0, DiagramStyle::pairColour(3, 7));
        painter.setPen(Qt::NoPen);
        painter.setBrush(gradient);
        painter.setOpacity(DiagramStyle::kBandOpacity + 0.2);
        painter.drawRect(r);
        painter.setOpacity(1.0);
    });
    keyRow(keys[1], [&](const QRectF& r) {
        painter.fillRect(r.adjusted(0, 2, 0, -2), DiagramStyle::kSelected);
    });
    keyRow(keys[2], [&](const QRectF& r) {
        painter.fillRect(QRectF(r.left(), r.center().y() - 1.5, r.width(), 3.0),
                         DiagramStyle::kLine);
        painter.setPen(QPen(DiagramStyle::kLine, 1.2));
        painter.setBrush(DiagramStyle::kMark);
        painter.drawEllipse(QPointF(r.left() + 8.0, r.center().y()), 3.0, 3.0);
        painter.drawRect(QRectF(r.right() - 11.0, r.center().y() - 3.0, 6.0, 6.0));
    });
    keyRow(keys[3], [&](const QRectF& r) {
        const QRectF bar = r.adjusted(4.0, 1.0, 0.0, -1.0);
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
    keyRow(keys[4], [&](const QRectF& r) {
        const double cy = r.center().y();
        painter.fillRect(QRectF(r.left(), cy - 1.5, r.width(), 3.0), DiagramStyle::kLine);
        painter.setPen(QPen(DiagramStyle::kEvaporation, 1.5, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(QPointF(r.left() + 6.0, cy - 2.0), QPointF(r.left() + 11.0, cy - 7.0));
        painter.setPen(QPen(DiagramStyle::kCondensation, 1.5, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(QPointF(r.right() - 12.0, cy + 7.0), QPointF(r.right() - 7.0, cy + 2.0));
    });
    painter.restore();
}

void DiagramDecorations::paintTimeCursor(QPainter& painter, const QRectF& axis,
                                         std::size_t frame) const {
    const double x = transform_.pixelX(double(frame));
    if (x < transform_.plot.left() - 1.0 || x > transform_.plot.right() + 1.0)
        return;
    painter.save();
    // Two whole pixels wide: crisp, and the same colour at every pixel it covers.
    const double left = std::round(x) - 1.0;
    painter.fillRect(QRectF(left, transform_.plot.top(), 2.0, axis.top() - transform_.plot.top()),
                     DiagramStyle::kTimeCursor);
    painter.setRenderHint(QPainter::Antialiasing, true);
    // A tab on the axis with the frame number.
    painter.setFont(pixelFont(painter, kLabelPixels, true));
    const QString text = QString::number(frame);
    const double width = QFontMetricsF(painter.font()).horizontalAdvance(text) + 10.0;
    const QRectF tab(x - width / 2, axis.top() + 4.0, width, kLabelPixels + 6.0);
    painter.setPen(Qt::NoPen);
    painter.setBrush(DiagramStyle::kTimeCursor);
    painter.drawRoundedRect(tab, 3.0, 3.0);
    painter.setPen(Qt::white);
    painter.drawText(tab, Qt::AlignCenter, text);
    painter.restore();
}

} // namespace coalesce::views
