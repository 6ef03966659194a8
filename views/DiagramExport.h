#pragma once
// The evolution diagram in a file (ARCHITECTURE.md §7): SVG and PDF as vectors (lines and
// bands as paths; only a diagram too big for that keeps its thinnest items as one embedded
// image), PNG as pixels, of the part on screen or the whole diagram, painted by the same code
// as the screen (EvolutionDiagramPainter, DiagramDecorations). Needs no widget, so the command
// line can export too; a QGuiApplication must exist (fonts). Files appear atomically; errors
// are model::Error naming the file. Any thread that may paint (one export at a time per thread).

#include "model/DiagramState.h"
#include "views/DiagramHighlight.h"
#include "views/EvolutionDiagramScene.h"

#include <QSize>
#include <QString>
#include <optional>
#include <string>

class QPainter;

namespace coalesce::views {

class DiagramExport {
public:
    enum class Format { Svg, Pdf, Png };

    struct Request {
        std::string path;
        Format format = Format::Svg;
        // The figure in pixels (SVG and PDF: at 96 per inch); PNG multiplies by pixelRatio.
        QSize size{1600, 900};
        double pixelRatio = 1.0;
        // The part of the diagram; nullopt: all of it.
        std::optional<model::DiagramViewport> viewport;
        DiagramHighlight highlight;
        std::optional<std::size_t> currentFrame; // drawn as the time cursor when set
        bool legend = true;
    };

    // ".svg", ".pdf", ".png" (any case); nullopt for another name.
    static std::optional<Format> formatOf(const std::string& path);
    // Writes the file; throws model::Error naming it when it cannot.
    static void write(const EvolutionDiagramScene& scene, const Request& request);
    // What write() puts on the page, on any paint device of request.size.
    static void paint(QPainter& painter, const EvolutionDiagramScene& scene,
                      const Request& request);
};

} // namespace coalesce::views
