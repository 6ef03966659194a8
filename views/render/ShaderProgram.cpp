#include "views/render/ShaderProgram.h"

#include "model/data/Error.h"

#include <QFile>
#include <QOpenGLShaderProgram>

namespace coalesce::views::render {
namespace {

[[noreturn]] void fail(const QOpenGLShaderProgram& program, const QString& what,
                       const QString& resource) {
    throw model::Error(QStringLiteral("%1: %2").arg(what, program.log().trimmed()).toStdString(),
                       model::ErrorContext::inFile(resource.toStdString(), "GLSL"));
}

QByteArray sourceWithDefines(const QString& resource, const QStringList& defines) {
    QFile file(resource);
    if (!file.open(QIODevice::ReadOnly))
        throw model::Error("shader source is missing from the binary",
                           model::ErrorContext::inFile(resource.toStdString(), "GLSL"));
    QByteArray source = file.readAll();
    if (defines.isEmpty())
        return source;
    QByteArray lines;
    for (const QString& name : defines)
        lines += "#define " + name.toUtf8() + '\n';
    // After the #version line, which must come first; line numbers in compiler logs then
    // shift by the number of defines.
    const qsizetype afterVersion = source.indexOf('\n') + 1;
    source.insert(afterVersion, lines);
    return source;
}

void addStage(QOpenGLShaderProgram& program, QOpenGLShader::ShaderType type,
              const QString& resource, const QStringList& defines, const QString& what) {
    if (!program.addShaderFromSourceCode(type, sourceWithDefines(resource, defines)))
        fail(program, what, resource);
}

} // namespace

std::unique_ptr<QOpenGLShaderProgram> buildShaderProgram(const QString& vertexResource,
                                                         const QString& fragmentResource,
                                                         const QStringList& defines) {
    auto program = std::make_unique<QOpenGLShaderProgram>();
    addStage(*program, QOpenGLShader::Vertex, vertexResource, defines,
             QStringLiteral("vertex shader does not compile"));
    addStage(*program, QOpenGLShader::Fragment, fragmentResource, defines,
             QStringLiteral("fragment shader does not compile"));
    if (!program->link())
        fail(*program, QStringLiteral("shader program does not link"), vertexResource);
    return program;
}

std::unique_ptr<QOpenGLShaderProgram> buildComputeProgram(const QString& computeResource,
                                                          const QStringList& defines) {
    auto program = std::make_unique<QOpenGLShaderProgram>();
    addStage(*program, QOpenGLShader::Compute, computeResource, defines,
             QStringLiteral("compute shader does not compile"));
    if (!program->link())
        fail(*program, QStringLiteral("shader program does not link"), computeResource);
    return program;
}

} // namespace coalesce::views::render
