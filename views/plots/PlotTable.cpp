#include "views/plots/PlotTable.h"

#include <QRegularExpression>

namespace coalesce::views {
namespace {

template <typename Cell> QString joined(const PlotTable& table, QChar separator, Cell cell) {
    QString text;
    const auto line = [&](const QStringList& cells) {
        QStringList out;
        for (const QString& c : cells)
            out << cell(c);
        text += out.join(separator) + QLatin1Char('\n');
    };
    line(table.header);
    for (const QStringList& row : table.rows)
        line(row);
    return text;
}

} // namespace

QString PlotTable::toTabSeparated() const {
    static const QRegularExpression kBreaks(QStringLiteral("[\t\r\n]"));
    return joined(*this, QLatin1Char('\t'), [](const QString& c) {
        return QString(c).replace(kBreaks, QStringLiteral(" "));
    });
}

QString PlotTable::toCsv() const {
    return joined(*this, QLatin1Char(','), [](const QString& c) {
        if (!c.contains(QLatin1Char(',')) && !c.contains(QLatin1Char('"')) &&
            !c.contains(QLatin1Char('\n')) && !c.contains(QLatin1Char('\r')))
            return c;
        return QLatin1Char('"') + QString(c).replace(QStringLiteral("\""), QStringLiteral("\"\"")) +
               QLatin1Char('"');
    });
}

} // namespace coalesce::views
