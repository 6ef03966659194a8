#pragma once
// File names between Qt and the model: the model opens files by their bytes as the system
// gives them (std::string), Qt names them in Unicode. QFile's codec does both ways, so a name
// that is not valid UTF-8 survives the round trip.

#include <QByteArray>
#include <QFile>
#include <QString>
#include <string>

namespace coalesce::app {

inline std::string toNativePath(const QString& path) {
    return QFile::encodeName(path).toStdString();
}

inline QString fromNativePath(const std::string& path) {
    return QFile::decodeName(QByteArray::fromStdString(path));
}

} // namespace coalesce::app
