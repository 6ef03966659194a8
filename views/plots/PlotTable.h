#pragma once
// The values one observables plot shows, as a table (ARCHITECTURE.md §7): what Copy puts on the
// clipboard (tab-separated) and Export CSV writes (comma-separated, RFC 4180 quoting). Column
// names are the README's. Plain value; any thread.

#include <QString>
#include <QStringList>
#include <vector>

namespace coalesce::views {

struct PlotTable {
    QStringList header;
    std::vector<QStringList> rows; // as many cells as the header

    // One line per row after the header, cells separated by tabs (tabs and line breaks in a
    // cell become spaces), each line ending in '\n'.
    QString toTabSeparated() const;
    // The same as CSV: a cell with a comma, a quote or a line break is quoted.
    QString toCsv() const;
};

} // namespace coalesce::views
