// Exporting the evolution diagram without a widget: SVG is a valid document with a path per
// line and band, PDF a real PDF, PNG an image with the lines where the geometry puts them;
// the visible part and the whole diagram differ; bad names and places are refused with the
// file named.
#include "views/DiagramExport.h"

#include "model/data/Error.h"
#include "tests/support/GuiApplicationEnvironment.h"
#include "tests/support/SmallDiagram.h"
#include "views/DiagramDecorations.h"
#include "views/DiagramTransform.h"

#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <gtest/gtest.h>

using namespace coalesce;
using views::DiagramExport;

namespace {

const auto* const environment =
    ::testing::AddGlobalTestEnvironment(new tests::GuiApplicationEnvironment);

class DiagramExportTest : public ::testing::Test {
protected:
    QTemporaryDir dir_;
    std::shared_ptr<const views::EvolutionDiagramScene> scene_ = tests::smallDiagram();

    DiagramExport::Request request(const char* name, DiagramExport::Format format) {
        DiagramExport::Request r;
        r.path = dir_.filePath(name).toStdString();
        r.format = format;
        r.size = QSize(800, 400);
        return r;
    }
    static QByteArray bytesOf(const std::string& path) {
        QFile file(QString::fromStdString(path));
        return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
    }
};

TEST_F(DiagramExportTest, SvgIsAValidDocumentWithAPathPerItem) {
    const auto r = request("diagram.svg", DiagramExport::Format::Svg);
    DiagramExport::write(*scene_, r);
    QXmlStreamReader xml(bytesOf(r.path));
    int paths = 0;
    bool svgRoot = false;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        svgRoot |= xml.name() == QLatin1String("svg");
        paths += xml.name() == QLatin1String("path");
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_TRUE(svgRoot);
    // Three lines and two bands at least, as vectors, besides axis and legend.
    EXPECT_GE(paths, 5);
    EXPECT_EQ(bytesOf(r.path).count("<image"), 0); // nothing rasterised at this size
}

TEST_F(DiagramExportTest, PdfIsAPdfDocument) {
    const auto r = request("diagram.pdf", DiagramExport::Format::Pdf);
    DiagramExport::write(*scene_, r);
    const QByteArray pdf = bytesOf(r.path);
    EXPECT_TRUE(pdf.startsWith("%PDF-"));
    EXPECT_TRUE(pdf.trimmed().endsWith("%%EOF"));
    EXPECT_GT(pdf.size(), 2000);
}

TEST_F(DiagramExportTest, PngShowsTheLinesWhereTheGeometryPutsThem) {
    auto r = request("diagram.png", DiagramExport::Format::Png);
    r.pixelRatio = 2.0;
    r.legend = false;
    DiagramExport::write(*scene_, r);
    QImage image;
    ASSERT_TRUE(image.load(QString::fromStdString(r.path)));
    EXPECT_EQ(image.size(), QSize(1600, 800));
    const views::DiagramTransform transform{
        views::DiagramTransform::fitting(scene_->bounds()),
        views::DiagramDecorations::layout(QSizeF(r.size), scene_->timesteps(), false).plot};
    const auto pixel = [&](double x, double y) {
        return image.pixel((transform.toPixel(QPointF(x, y)) * 2.0).toPoint());
    };
    EXPECT_LT(qGray(pixel(1.2, 6.5)), 80);  // line 1
    EXPECT_LT(qGray(pixel(0.5, 1.5)), 80);  // line 0
    EXPECT_GT(qGray(pixel(3.9, 3.0)), 240); // nothing
}

TEST_F(DiagramExportTest, TheVisiblePartShowsLessThanTheWholeDiagram) {
    auto whole = request("whole.png", DiagramExport::Format::Png);
    auto part = request("part.png", DiagramExport::Format::Png);
    part.viewport = model::DiagramViewport{2.6, 4.6, 7.5, 10.5}; // around line 2 only
    DiagramExport::write(*scene_, whole);
    DiagramExport::write(*scene_, part);
    EXPECT_NE(bytesOf(whole.path), bytesOf(part.path));
    QImage image(QString::fromStdString(part.path));
    const views::DiagramTransform transform{
        *part.viewport, views::DiagramDecorations::layout(QSizeF(part.size), {}, true).plot};
    EXPECT_LT(qGray(image.pixel(transform.toPixel(QPointF(3.8, 9.0)).toPoint())), 80);
}

TEST_F(DiagramExportTest, FormatsComeFromTheSuffix) {
    EXPECT_EQ(DiagramExport::formatOf("a/b.SVG"), DiagramExport::Format::Svg);
    EXPECT_EQ(DiagramExport::formatOf("b.pdf"), DiagramExport::Format::Pdf);
    EXPECT_EQ(DiagramExport::formatOf("b.png"), DiagramExport::Format::Png);
    EXPECT_FALSE(DiagramExport::formatOf("b.jpeg"));
}

TEST_F(DiagramExportTest, AFileThatCannotBeWrittenIsRefusedWithItsName) {
    auto r = request("missing/dir/diagram.svg", DiagramExport::Format::Svg);
    try {
        DiagramExport::write(*scene_, r);
        FAIL() << "no error";
    } catch (const model::Error& error) {
        EXPECT_NE(std::string(error.what()).find("diagram.svg"), std::string::npos);
    }
    r = request("tiny.svg", DiagramExport::Format::Svg);
    r.size = QSize(4, 4);
    EXPECT_THROW(DiagramExport::write(*scene_, r), model::Error);
    EXPECT_FALSE(QFile::exists(QString::fromStdString(r.path)));
}

} // namespace
