#include "views/render/ShaderProgram.h"

#include "model/data/Error.h"

#include <QFile>
#include <QOpenGLShaderProgram>

namespace coalesce::views::render {
namespace {

QByteArray readResource(const QString& resource) {
    QFile file(resource);
    if (!file.open(QIODevice::ReadOnly))
        throw model::Error("shader source missing",
                           model::ErrorContext::inFile(resource.toStdString(), "GLSL"));
    return file.readAll();
}

// The stage's source with its libraries spliced in after the #version line.
QByteArray composedSource(const ShaderStage& stage) {
    const QByteArray main = readResource(stage.resource);
    const qsizetype versionEnd = main.indexOf('\n');
    if (!main.startsWith("#version") || versionEnd < 0)
        throw model::Error("shader does not start with a #version line",
                           model::ErrorContext::inFile(stage.resource.toStdString(), "GLSL"));
    QByteArray source = main.left(versionEnd + 1);
    for (qsizetype k = 0; k < stage.libraries.size(); ++k)
        source +=
            "#line 1 " + QByteArray::number(k + 1) + '\n' + readResource(stage.libraries[k]) + '\n';
    if (!stage.libraries.isEmpty())
        source += "#line 2 0\n";
    return source + main.mid(versionEnd + 1);
}

QString describe(const ShaderStage& stage) {
    QString text = stage.resource;
    for (qsizetype k = 0; k < stage.libraries.size(); ++k)
        text += QStringLiteral(" (source %1: %2)").arg(k + 1).arg(stage.libraries[k]);
    return text;
}

} // namespace

std::unique_ptr<QOpenGLShaderProgram> buildShaderProgram(const ShaderStage& vertex,
                                                         const ShaderStage& fragment) {
    auto program = std::make_unique<QOpenGLShaderProgram>();
    const auto fail = [&](const QString& what, const ShaderStage& stage) {
        throw model::Error(
            QStringLiteral("%1: %2").arg(what, program->log().trimmed()).toStdString(),
            model::ErrorContext::inFile(describe(stage).toStdString(), "GLSL"));
    };
    if (!program->addShaderFromSourceCode(QOpenGLShader::Vertex, composedSource(vertex)))
        fail(QStringLiteral("vertex shader does not compile"), vertex);
    if (!program->addShaderFromSourceCode(QOpenGLShader::Fragment, composedSource(fragment)))
        fail(QStringLiteral("fragment shader does not compile"), fragment);
    if (!program->link())
        fail(QStringLiteral("shader program does not link"), vertex);
    return program;
}

} // namespace coalesce::views::render
