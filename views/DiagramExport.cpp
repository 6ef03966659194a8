#include "views/DiagramExport.h"

#include "model/data/Error.h"
#include "model/io/AtomicFileWriter.h"
#include "views/DiagramDecorations.h"
#include "views/EvolutionDiagramPainter.h"

#include <QBuffer>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <algorithm>
#include <cctype>

namespace coalesce::views {
namespace {

// SVG and PDF count 96 pixels to the inch, as the screen does.
constexpr int kVectorDpi = 96;

bool endsWith(std::string text, const std::string& suffix) {
    std::ranges::transform(text, text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void writeAtomically(const std::string& path, const QByteArray& bytes) {
    model::io::AtomicFileWriter file(path);
    file.append(bytes.constData(), std::size_t(bytes.size()));
    file.commit();
}

} // namespace

std::optional<DiagramExport::Format> DiagramExport::formatOf(const std::string& path) {
    if (endsWith(path, ".svg"))
        return Format::Svg;
    if (endsWith(path, ".pdf"))
        return Format::Pdf;
    if (endsWith(path, ".png"))
        return Format::Png;
    return std::nullopt;
}

void DiagramExport::paint(QPainter& painter, const EvolutionDiagramScene& scene,
                          const Request& request) {
    const QSizeF size(request.size);
    const DiagramDecorations::Layout layout =
        DiagramDecorations::layout(size, scene.timesteps(), request.legend);
    const DiagramTransform transform{request.viewport ? *request.viewport
                                                      : DiagramTransform::fitting(scene.bounds()),
                                     layout.plot};
    const QRectF& axis = layout.axis;
    const DiagramDecorations decorations(transform, scene.timesteps(), scene.frameCount());
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    decorations.paintBackground(painter, QRectF(QPointF(0, 0), size));
    const EvolutionDiagramScene::Visible visible =
        scene.itemsIn(transform.toDiagram(transform.plot));
    const DiagramDetail detail = DiagramDetail::choose(
        scene, transform, visible,
        request.format == Format::Png ? DiagramDetail::kImageFile : DiagramDetail::kVectorFile);
    EvolutionDiagramPainter(scene, transform, request.highlight)
        .paintItems(painter, transform.plot.toAlignedRect(), detail, &visible);
    decorations.paintTimeAxis(painter, axis);
    if (request.currentFrame && *request.currentFrame < scene.frameCount())
        decorations.paintTimeCursor(painter, axis, *request.currentFrame);
    if (request.legend)
        decorations.paintLegend(painter, layout.legend, scene.maxSize());
}

void DiagramExport::write(const EvolutionDiagramScene& scene, const Request& request) {
    const auto fail = [&](const std::string& why) {
        throw model::Error("cannot export the diagram to " + request.path + ": " + why,
                           model::ErrorContext::inFile(request.path));
    };
    if (request.size.width() < 16 || request.size.height() < 16 || request.size.width() > 20000 ||
        request.size.height() > 20000)
        fail("the size must be 16 to 20000 pixels a side");
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    switch (request.format) {
    case Format::Svg: {
        QSvgGenerator svg;
        svg.setOutputDevice(&buffer);
        svg.setSize(request.size);
        svg.setViewBox(QRect(QPoint(0, 0), request.size));
        svg.setResolution(kVectorDpi);
        svg.setTitle(QStringLiteral("Coalesce evolution diagram"));
        QPainter painter(&svg);
        paint(painter, scene, request);
        if (!painter.end())
            fail("the SVG could not be made");
        break;
    }
    case Format::Pdf: {
        QPdfWriter pdf(&buffer);
        pdf.setCreator(QStringLiteral("Coalesce"));
        pdf.setTitle(QStringLiteral("Coalesce evolution diagram"));
        pdf.setResolution(kVectorDpi);
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setPageSize(QPageSize(QSizeF(request.size) * 72.0 / kVectorDpi, QPageSize::Point,
                                  QString(), QPageSize::ExactMatch));
        QPainter painter(&pdf);
        if (!painter.isActive())
            fail("the PDF could not be started");
        paint(painter, scene, request);
        painter.end();
        break;
    }
    case Format::Png: {
        const double ratio = std::clamp(request.pixelRatio, 0.25, 8.0);
        QImage image((QSizeF(request.size) * ratio).toSize(), QImage::Format_ARGB32_Premultiplied);
        image.setDevicePixelRatio(ratio);
        QPainter painter(&image);
        paint(painter, scene, request);
        painter.end();
        if (!image.save(&buffer, "PNG"))
            fail("the PNG could not be encoded");
        break;
    }
    }
    buffer.close();
    writeAtomically(request.path, bytes);
}

} // namespace coalesce::views
