#pragma once
// Builds GLSL programs from the shaders compiled into the binary (:/shaders/...).
// Needs a current context; throws model::Error naming the shader and carrying the
// compiler's log when a stage does not compile or the program does not link.

#include <QString>
#include <QStringList>
#include <memory>

class QOpenGLShaderProgram;

namespace coalesce::views::render {

// `defines` become `#define NAME` lines right after each stage's #version line, so one
// source can serve variants of a program (e.g. SphereRenderer's depth-only occluders).
std::unique_ptr<QOpenGLShaderProgram> buildShaderProgram(const QString& vertexResource,
                                                         const QString& fragmentResource,
                                                         const QStringList& defines = {});

// A compute program from one resource.
std::unique_ptr<QOpenGLShaderProgram> buildComputeProgram(const QString& computeResource,
                                                          const QStringList& defines = {});

} // namespace coalesce::views::render
