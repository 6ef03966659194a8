#pragma once
// For GoogleTest programs that paint (QPainter on images, SVG, PDF: fonts need a
// QGuiApplication) without a display: the application made before any test runs, on Qt's
// offscreen platform unless the environment names another.

#include <QGuiApplication>
#include <gtest/gtest.h>
#include <memory>

namespace coalesce::tests {

class GuiApplicationEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        static int argc = 1;
        static char name[] = "coalesce-paint-test";
        static char* argv[] = {name, nullptr};
        application_ = std::make_unique<QGuiApplication>(argc, argv);
    }
    void TearDown() override { application_.reset(); }

private:
    std::unique_ptr<QGuiApplication> application_;
};

} // namespace coalesce::tests
