#include "views/plots/ObservablesPlot.h"

#include "model/data/Error.h"
#include "model/io/AtomicFileWriter.h"
#include "views/plots/QCustomPlotHeader.h"

#include <QApplication>
#include <QBuffer>
#include <QClipboard>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QPdfWriter>
#include <QShortcut>
#include <QSvgGenerator>
#include <QVBoxLayout>
#include <charconv>

namespace coalesce::views {
namespace {

constexpr int kVectorDpi = 96; // SVG and PDF pages measure the plot at 96 pixels per inch

[[noreturn]] void failExport(const QString& path, const std::string& why) {
    throw model::Error("cannot export the plot to " + path.toStdString() + ": " + why,
                       model::ErrorContext::inFile(path.toStdString()));
}

void writeAtomically(const QString& path, const QByteArray& bytes) {
    model::io::AtomicFileWriter file(path.toStdString());
    file.append(bytes.constData(), std::size_t(bytes.size()));
    file.commit();
}

} // namespace

ObservablesPlot::ObservablesPlot(QString key, QString title, QWidget* parent)
    : QWidget(parent), key_(std::move(key)), title_(std::move(title)),
      plot_(new QCustomPlot(this)) {
    plot_->setObjectName(key_ + QStringLiteral("Plot"));
    plot_->setMinimumSize(260, 200);
    plot_->setFocusPolicy(Qt::ClickFocus); // for Ctrl+C
    plot_->setAntialiasedElements(QCP::aeAll);
    plot_->setNoAntialiasingOnDrag(true); // panning stays fluid on big runs
    plot_->plotLayout()->insertRow(0);
    QFont titleFont = font();
    titleFont.setBold(true);
    shownTitle_ = new QCPTextElement(plot_, title_, titleFont);
    plot_->plotLayout()->addElement(0, 0, shownTitle_);
    // The legend in a row of its own under the plot, never over the data.
    QCPLegend* legend = plot_->legend;
    plot_->axisRect()->insetLayout()->take(legend);
    plot_->plotLayout()->addElement(2, 0, legend);
    plot_->plotLayout()->setRowStretchFactor(0, 0.001);
    plot_->plotLayout()->setRowStretchFactor(2, 0.001);
    legend->setVisible(true);
    legend->setFont(font());
    legend->setBorderPen(Qt::NoPen);
    legend->setBrush(Qt::NoBrush);
    legend->setFillOrder(QCPLegend::foColumnsFirst);
    legend->setWrap(3);
    legend->setMargins(QMargins(4, 0, 4, 2));
    plot_->setToolTip(tr("Right-click: copy the values, export them as CSV or the plot as an "
                         "image. Drag to pan, wheel to zoom, double-click to fit."));
    plot_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(plot_, &QWidget::customContextMenuRequested, this, &ObservablesPlot::showContextMenu);
    connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] { rebuild(); });
    auto* copy = new QShortcut(QKeySequence::Copy, this, this, &ObservablesPlot::copyToClipboard);
    copy->setContext(Qt::WidgetWithChildrenShortcut);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_);
}

void ObservablesPlot::setRuns(std::vector<PlotRun> runs) {
    runs_ = std::move(runs);
    rebuild();
}

void ObservablesPlot::setCurrentFrame(std::size_t frame) {
    if (frame == currentFrame_)
        return;
    currentFrame_ = frame;
    frameChanged();
}

void ObservablesPlot::copyToClipboard() const {
    QApplication::clipboard()->setText(table().toTabSeparated());
}

void ObservablesPlot::exportCsv(const QString& path) const {
    try {
        writeAtomically(path, table().toCsv().toUtf8());
    } catch (const model::Error& e) {
        failExport(path, e.what());
    }
}

void ObservablesPlot::exportImage(const QString& path, QSize size) const {
    if (size.isEmpty())
        size = plot_->size().expandedTo(QSize(400, 300));
    const QString suffix = QFileInfo(path).suffix().toLower();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (suffix == QLatin1String("png")) {
        const QPixmap pixels = plot_->toPixmap(size.width(), size.height(), 2.0);
        if (pixels.isNull() || !pixels.save(&buffer, "PNG"))
            failExport(path, "the PNG could not be made");
    } else if (suffix == QLatin1String("svg")) {
        QSvgGenerator svg;
        svg.setOutputDevice(&buffer);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setResolution(kVectorDpi);
        svg.setTitle(QStringLiteral("Coalesce: ") + title_);
        QCPPainter painter(&svg);
        painter.setMode(QCPPainter::pmVectorized);
        plot_->toPainter(&painter, size.width(), size.height());
        if (!painter.end())
            failExport(path, "the SVG could not be made");
    } else if (suffix == QLatin1String("pdf")) {
        QPdfWriter pdf(&buffer);
        pdf.setCreator(QStringLiteral("Coalesce"));
        pdf.setTitle(QStringLiteral("Coalesce: ") + title_);
        pdf.setResolution(kVectorDpi);
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setPageSize(QPageSize(QSizeF(size) * 72.0 / kVectorDpi, QPageSize::Point, QString(),
                                  QPageSize::ExactMatch));
        QCPPainter painter(&pdf);
        if (!painter.isActive())
            failExport(path, "the PDF could not be started");
        painter.setMode(QCPPainter::pmVectorized);
        plot_->toPainter(&painter, size.width(), size.height());
        painter.end();
    } else {
        failExport(path, "the name must end in .png, .svg or .pdf");
    }
    buffer.close();
    try {
        writeAtomically(path, bytes);
    } catch (const model::Error& e) {
        failExport(path, e.what());
    }
}

void ObservablesPlot::setShownTitle(const QString& text) {
    shownTitle_->setText(text);
}

void ObservablesPlot::styleAxes(QCPAxisRect& rect) {
    for (QCPAxis* axis : rect.axes()) {
        axis->setBasePen(QPen(QColor(90, 90, 90)));
        axis->setTickPen(QPen(QColor(90, 90, 90)));
        axis->setSubTickPen(QPen(QColor(140, 140, 140)));
        axis->grid()->setPen(QPen(QColor(225, 225, 225), 0, Qt::SolidLine));
        axis->grid()->setSubGridVisible(false);
    }
}

QString ObservablesPlot::number(double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    return QString::fromLatin1(text, end - text);
}

void ObservablesPlot::showContextMenu(const QPoint& at) {
    QMenu menu(this);
    menu.addAction(tr("Copy Values"), QKeySequence::Copy, this, &ObservablesPlot::copyToClipboard);
    menu.addAction(tr("Export Values as CSV…"), this, &ObservablesPlot::askForCsvPath);
    menu.addAction(tr("Export Image (PNG, SVG, PDF)…"), this, &ObservablesPlot::askForImagePath);
    menu.exec(plot_->mapToGlobal(at));
}

void ObservablesPlot::askForCsvPath() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export %1 as CSV").arg(title_),
                                     key_ + QStringLiteral(".csv"), tr("CSV table (*.csv)"));
    if (path.isEmpty())
        return;
    try {
        exportCsv(path);
        Q_EMIT exported(tr("Exported the values of %1 to %2").arg(title_, path));
    } catch (const model::Error& e) {
        Q_EMIT exportFailed(QString::fromStdString(e.what()));
    }
}

void ObservablesPlot::askForImagePath() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export %1 as an image").arg(title_), key_ + QStringLiteral(".svg"),
        tr("SVG, vectors (*.svg);;PDF, vectors (*.pdf);;PNG image (*.png)"));
    if (path.isEmpty())
        return;
    try {
        exportImage(path);
        Q_EMIT exported(tr("Exported %1 to %2").arg(title_, path));
    } catch (const model::Error& e) {
        Q_EMIT exportFailed(QString::fromStdString(e.what()));
    }
}

} // namespace coalesce::views
