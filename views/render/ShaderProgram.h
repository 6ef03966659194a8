#pragma once
// Builds GLSL programs from the shaders compiled into the binary (:/shaders/...). A stage may
// include libraries (shared GLSL without #version, e.g. lighting.glsl): their text goes right
// after the stage's #version line, in the given order, with #line directives so compiler
// messages name source string k for the k-th library and 0 for the stage itself. Needs a
// current context; throws model::Error naming the shader and carrying the compiler's log
// when a stage does not compile or the program does not link.

#include <QString>
#include <QStringList>
#include <memory>

class QOpenGLShaderProgram;

namespace coalesce::views::render {

struct ShaderStage {
    // Implicit: a plain resource name is a stage without libraries.
    ShaderStage(QString resource, QStringList libraries = {})
        : resource(std::move(resource)), libraries(std::move(libraries)) {}

    QString resource;      // e.g. ":/shaders/sphere.frag", starts with #version
    QStringList libraries; // e.g. {":/shaders/lighting.glsl"}
};

std::unique_ptr<QOpenGLShaderProgram> buildShaderProgram(const ShaderStage& vertex,
                                                         const ShaderStage& fragment);

} // namespace coalesce::views::render
