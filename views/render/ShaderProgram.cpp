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

// The stage's source with the defines and libraries spliced in after the #version line;
// #line directives keep the compiler's line numbers those of each file.
QByteArray composedSource(const ShaderStage& stage, const QStringList& defines) {
    const QByteArray main = readResource(stage.resource);
    const qsizetype versionEnd = main.indexOf('\n');
    if (!main.startsWith("#version") || versionEnd < 0)
        throw model::Error("shader does not start with a #version line",
                           model::ErrorContext::inFile(stage.resource.toStdString(), "GLSL"));
    QByteArray source = main.left(versionEnd + 1);
    for (const QString& name : defines)
        source += "#define " + name.toUtf8() + '\n';
    for (qsizetype k = 0; k < stage.libraries.size(); ++k)
        source +=
            "#line 1 " + QByteArray::number(k + 1) + '\n' + readResource(stage.libraries[k]) + '\n';
    if (!stage.libraries.isEmpty() || !defines.isEmpty())
        source += "#line 2 0\n";
    return source + main.mid(versionEnd + 1);
}

QString describe(const ShaderStage& stage) {
    QString text = stage.resource;
    for (qsizetype k = 0; k < stage.libraries.size(); ++k)
        text += QStringLiteral(" (source %1: %2)").arg(k + 1).arg(stage.libraries[k]);
    return text;
}

[[noreturn]] void fail(const QOpenGLShaderProgram& program, const QString& what,
                       const ShaderStage& stage) {
    throw model::Error(QStringLiteral("%1: %2").arg(what, program.log().trimmed()).toStdString(),
                       model::ErrorContext::inFile(describe(stage).toStdString(), "GLSL"));
}

void addStage(QOpenGLShaderProgram& program, QOpenGLShader::ShaderType type,
              const ShaderStage& stage, const QStringList& defines, const QString& what) {
    if (!program.addShaderFromSourceCode(type, composedSource(stage, defines)))
        fail(program, what, stage);
}

} // namespace

std::unique_ptr<QOpenGLShaderProgram> buildShaderProgram(const ShaderStage& vertex,
                                                         const ShaderStage& fragment,
                                                         const QStringList& defines) {
    auto program = std::make_unique<QOpenGLShaderProgram>();
    addStage(*program, QOpenGLShader::Vertex, vertex, defines,
             QStringLiteral("vertex shader does not compile"));
    addStage(*program, QOpenGLShader::Fragment, fragment, defines,
             QStringLiteral("fragment shader does not compile"));
    if (!program->link())
        fail(*program, QStringLiteral("shader program does not link"), vertex);
    return program;
}

std::unique_ptr<QOpenGLShaderProgram> buildComputeProgram(const ShaderStage& compute,
                                                          const QStringList& defines) {
    auto program = std::make_unique<QOpenGLShaderProgram>();
    addStage(*program, QOpenGLShader::Compute, compute, defines,
             QStringLiteral("compute shader does not compile"));
    if (!program->link())
        fail(*program, QStringLiteral("shader program does not link"), compute);
    return program;
}

} // namespace coalesce::views::render
