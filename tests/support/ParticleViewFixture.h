#pragma once
// What the ParticleView GUI tests share: a view of a fixed size, shown and exposed (the
// first frame includes shader JIT), whose GL errors are collected so that any fails the
// test; grabs kept as PNGs under COALESCE_SCREENSHOT_DIR; red and blue test types.

#include "model/data/ParticleTypes.h"
#include "views/ParticleView.h"

#include <QDir>
#include <QImage>
#include <QString>
#include <QStringList>
#include <QTest>
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <numbers>

namespace coalesce::tests {

inline constexpr int kViewWidth = 400;
inline constexpr int kViewHeight = 300;
inline constexpr int kExposeTimeoutMs = 60000;
inline const glm::vec3 kRed{0.9f, 0.1f, 0.1f};
inline const glm::vec3 kBlue{0.1f, 0.2f, 0.9f};

// Types "R" and "B" of one radius.
// How two RGBA images of one size differ, channel by channel: the largest difference and
// the pixels that differ by more than `loudAbove` in some channel.
struct ImageDifference {
    int largest = 0;
    int loud = 0;
};
inline ImageDifference differenceOf(const QImage& a, const QImage& b, int loudAbove) {
    ImageDifference d;
    for (int y = 0; y < a.height(); ++y) {
        const uchar* p = a.constScanLine(y);
        const uchar* q = b.constScanLine(y);
        for (int x = 0; x < a.width(); ++x) {
            int difference = 0;
            for (int c = 0; c < 4; ++c)
                difference = std::max(difference, std::abs(p[4 * x + c] - q[4 * x + c]));
            d.largest = std::max(d.largest, difference);
            d.loud += difference > loudAbove;
        }
    }
    return d;
}

inline model::ParticleTypes redAndBlueTypes(double radius = 1.0) {
    model::ParticleTypes types;
    types.set(types.ensure("R"), {"R", radius, kRed, 1.0});
    types.set(types.ensure("B"), {"B", radius, kBlue, 1.0});
    return types;
}

// Looking down the z axis onto the x-y plane from `distance`, orthographic: world x and y map
// to image columns and rows linearly, so a test can say where a glyph lands.
inline views::CameraState topDownCamera(double distance = 30.0) {
    views::CameraState camera;
    camera.distance = distance;
    camera.yaw = std::numbers::pi / 2.0;
    camera.pitch = std::numbers::pi / 2.0;
    camera.projection = views::Projection::Orthographic;
    return camera;
}

class ParticleViewFixture {
protected:
    // `screenshotPrefix` starts the names of kept images.
    explicit ParticleViewFixture(QString screenshotPrefix = {})
        : screenshotPrefix_(std::move(screenshotPrefix)) {}

    // For init(): a new view, shown; fails the test without an OpenGL 4.5 core context.
    void openView() {
        errors_.clear();
        view_ = std::make_unique<views::ParticleView>();
        QObject::connect(view_.get(), &views::ParticleView::renderError, view_.get(),
                         [this](const QString& message) { errors_ << message; });
        view_->resize(kViewWidth, kViewHeight);
        view_->show();
        QVERIFY(QTest::qWaitForWindowExposed(view_.get(), kExposeTimeoutMs));
        QVERIFY2(!view_->glRendererInfo().isEmpty(), "no OpenGL 4.5 core context");
    }

    // For cleanup(): any GL error the test did not expect fails it.
    void closeView() {
        view_.reset();
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join(QLatin1Char('\n'))));
    }

    views::ParticleView& view() { return *view_; }

    // Renders and returns the framebuffer; kept as a PNG when asked for.
    QImage grab(const QString& tag = {}) {
        QImage image = view_->grabFramebuffer();
        if (const QByteArray dir = qgetenv("COALESCE_SCREENSHOT_DIR"); !dir.isEmpty()) {
            QString name = screenshotPrefix_ + QString::fromLatin1(QTest::currentTestFunction());
            if (QTest::currentDataTag())
                name += QLatin1Char('-') + QString::fromLatin1(QTest::currentDataTag());
            if (!tag.isEmpty())
                name += QLatin1Char('-') + tag;
            image.save(QDir(QString::fromLocal8Bit(dir)).filePath(name + QStringLiteral(".png")));
        }
        return image;
    }

    std::unique_ptr<views::ParticleView> view_;
    QStringList errors_; // GL errors reported since openView()

private:
    QString screenshotPrefix_;
};

} // namespace coalesce::tests
