// A plot's values as text: tab-separated for the clipboard, CSV with RFC 4180 quoting.

#include "views/plots/PlotTable.h"

#include <gtest/gtest.h>

using coalesce::views::PlotTable;

TEST(PlotTable, TabSeparatedHasOneLinePerRowAndNoTabsInCells) {
    const PlotTable table{{"run", "J"}, {{"a", "0.5"}, {"b\tc", "1"}}};
    EXPECT_EQ(table.toTabSeparated().toStdString(), "run\tJ\na\t0.5\nb c\t1\n");
}

TEST(PlotTable, CsvQuotesCellsWithCommasQuotesAndBreaks) {
    const PlotTable table{{"run", "unit"}, {{"a", "1 / (length^3, time)"}, {"say \"b\"", "x\ny"}}};
    EXPECT_EQ(table.toCsv().toStdString(),
              "run,unit\na,\"1 / (length^3, time)\"\n\"say \"\"b\"\"\",\"x\ny\"\n");
}
