#pragma once
// Builds GLSL programs from the shaders compiled into the binary (:/shaders/...).
// Needs a current context; throws model::Error naming the shader (and its libraries) and
// carrying the compiler's log when a stage does not compile or the program does not link.

#include <QString>
#include <QStringList>
#include <memory>

class QOpenGLShaderProgram;

namespace coalesce::views::render {

// One stage's source and the GLSL libraries (shared functions, no #version) spliced in
// after its #version line, each numbered as its own source string in compiler logs.
struct ShaderStage {
    // Implicit: a plain resource name is a stage without libraries.
    ShaderStage(QString resource, QStringList libraries = {})
        : resource(std::move(resource)), libraries(std::move(libraries)) {}

    QString resource;      // e.g. ":/shaders/sphere.frag", starts with #version
    QStringList libraries; // e.g. {":/shaders/lighting.glsl"}
};

// `defines` become `#define NAME` lines right after each stage's #version line, so one
// source can serve variants of a program (e.g. SphereRenderer's depth-only occluders).
std::unique_ptr<QOpenGLShaderProgram> buildShaderProgram(const ShaderStage& vertex,
                                                         const ShaderStage& fragment,
                                                         const QStringList& defines = {});

std::unique_ptr<QOpenGLShaderProgram> buildComputeProgram(const ShaderStage& compute,
                                                          const QStringList& defines = {});

} // namespace coalesce::views::render
