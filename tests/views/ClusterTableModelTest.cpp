#include "views/ClusterTableModel.h"

#include "tests/support/HandBuiltClusterRun.h"
#include "views/HighlightColours.h"

#include <QBrush>
#include <QSortFilterProxyModel>
#include <QStringList>
#include <gtest/gtest.h>

using coalesce::views::ClusterTableModel;

namespace {

QString cell(const QAbstractItemModel& model, int row, int column) {
    return model.data(model.index(row, column)).toString();
}

// One column of a model top to bottom, as display texts.
QStringList columnTexts(const QAbstractItemModel& model, int column) {
    QStringList out;
    for (int row = 0; row < model.rowCount(); ++row)
        out << cell(model, row, column);
    return out;
}

} // namespace

TEST(ClusterTableModelTest, WithoutARunThereAreNoRowsAndAMessageSaysWhy) {
    ClusterTableModel model;
    EXPECT_EQ(model.rowCount(), 0);
    EXPECT_EQ(model.columnCount(), ClusterTableModel::ColumnCount);
    EXPECT_TRUE(model.emptyMessage().contains(QStringLiteral("No cluster run")));
}

TEST(ClusterTableModelTest, AFrameOutsideTheRunShowsNoRowsAndSaysSo) {
    ClusterTableModel model;
    model.show(coalesce::tests::handBuiltClusterRun(), std::nullopt);
    EXPECT_EQ(model.rowCount(), 0);
    EXPECT_TRUE(model.emptyMessage().contains(QStringLiteral("not part of the run")));
    model.show(coalesce::tests::handBuiltClusterRun(), 7); // beyond the run's two frames
    EXPECT_EQ(model.rowCount(), 0);
    EXPECT_FALSE(model.frame().has_value());
}

TEST(ClusterTableModelTest, OneRowPerClusterWithTrackSizeGrowthAndGeometry) {
    ClusterTableModel model;
    model.show(coalesce::tests::handBuiltClusterRun(), 1);
    ASSERT_EQ(model.rowCount(), 3);
    EXPECT_TRUE(model.emptyMessage().isEmpty());
    EXPECT_EQ(columnTexts(model, ClusterTableModel::ClusterColumn), QStringList({"1", "2", "3"}));
    EXPECT_EQ(columnTexts(model, ClusterTableModel::TrackColumn), QStringList({"1", "0", "2"}));
    EXPECT_EQ(columnTexts(model, ClusterTableModel::SizeColumn), QStringList({"6", "2", "2"}));
    EXPECT_EQ(columnTexts(model, ClusterTableModel::GrowthColumn),
              QStringList({"+1", QStringLiteral("\u22121"), "new"}));
    EXPECT_EQ(cell(model, 0, ClusterTableModel::MassColumn), "6");
    EXPECT_EQ(cell(model, 0, ClusterTableModel::CentreYColumn), "4.250");
    EXPECT_EQ(cell(model, 1, ClusterTableModel::CentreXColumn), "10.250");
    EXPECT_EQ(cell(model, 0, ClusterTableModel::GyrationRadiusColumn), "1.300");
    EXPECT_EQ(cell(model, 0, ClusterTableModel::SemiAxisAColumn), "1.750");
    EXPECT_EQ(cell(model, 0, ClusterTableModel::SemiAxisBColumn), "1.250");
    EXPECT_EQ(cell(model, 0, ClusterTableModel::SemiAxisCColumn), "1.000");

    model.show(coalesce::tests::handBuiltClusterRun(), 0);
    EXPECT_EQ(columnTexts(model, ClusterTableModel::GrowthColumn), QStringList({"new", "new"}));
}

TEST(ClusterTableModelTest, HeadersNameTheQuantitiesAndTooltipsTheirUnits) {
    ClusterTableModel model;
    EXPECT_EQ(model.headerData(ClusterTableModel::GyrationRadiusColumn, Qt::Horizontal).toString(),
              "Rg");
    for (const int column : {ClusterTableModel::CentreXColumn, ClusterTableModel::SemiAxisCColumn,
                             ClusterTableModel::GyrationRadiusColumn})
        EXPECT_TRUE(model.headerData(column, Qt::Horizontal, Qt::ToolTipRole)
                        .toString()
                        .contains(QStringLiteral("length unit")));
    EXPECT_TRUE(model.headerData(ClusterTableModel::MassColumn, Qt::Horizontal, Qt::ToolTipRole)
                    .toString()
                    .contains(QStringLiteral("mass unit")));
}

TEST(ClusterTableModelTest, SortingIsNumericNotByText) {
    ClusterTableModel model;
    model.show(coalesce::tests::handBuiltClusterRun(), 1);
    QSortFilterProxyModel proxy;
    proxy.setSourceModel(&model);
    proxy.setSortRole(ClusterTableModel::SortRole);

    // As text "10.250" < "15.000" < "9.500"; as numbers 9.5 < 10.25 < 15.
    proxy.sort(ClusterTableModel::CentreXColumn, Qt::AscendingOrder);
    EXPECT_EQ(columnTexts(proxy, ClusterTableModel::CentreXColumn),
              QStringList({"9.500", "10.250", "15.000"}));
    // A birth sorts as growth by its whole size: after −1 and +1.
    proxy.sort(ClusterTableModel::GrowthColumn, Qt::AscendingOrder);
    EXPECT_EQ(columnTexts(proxy, ClusterTableModel::ClusterColumn), QStringList({"2", "1", "3"}));
    proxy.sort(ClusterTableModel::SizeColumn, Qt::DescendingOrder);
    EXPECT_EQ(columnTexts(proxy, ClusterTableModel::SizeColumn), QStringList({"6", "2", "2"}));
}

TEST(ClusterTableModelTest, ShowingAnotherFrameReplacesTheRows) {
    ClusterTableModel model;
    const auto run = coalesce::tests::handBuiltClusterRun();
    int resets = 0;
    QObject::connect(&model, &QAbstractItemModel::modelReset, [&] { ++resets; });
    model.show(run, 0);
    EXPECT_EQ(model.rowCount(), 2);
    model.show(run, 0); // the same run and frame: nothing to redo
    EXPECT_EQ(resets, 1);
    model.show(run, 1);
    EXPECT_EQ(model.rowCount(), 3);
    model.show(nullptr, 1);
    EXPECT_EQ(model.rowCount(), 0);
    EXPECT_EQ(resets, 3);
}

TEST(ClusterTableModelTest, CsvHasAHeaderAndPlainNumbersInTheGivenOrder) {
    ClusterTableModel model;
    model.show(coalesce::tests::handBuiltClusterRun(), 1);
    const QStringList lines = model.toCsv({2, 1}).split('\n', Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 3);
    EXPECT_EQ(lines[0], "cluster,track,size,growth,mass,x,y,z,rg,a,b,c");
    EXPECT_EQ(lines[1], "3,2,2,new,2,15,16,17,0.5,0.5,0.2,0.1");
    EXPECT_EQ(lines[2], "2,0,2,-1,2,10.25,2,3,0.5,0.6,0.4,0.3");
}

TEST(ClusterTableModelTest, RowsAreShadedByTheirOverlapAndTheBrushedOnesHighlighted) {
    ClusterTableModel model;
    model.show(coalesce::tests::handBuiltClusterRun(), 1);
    const auto background = [&](int row) {
        return model.data(model.index(row, 0), Qt::BackgroundRole).value<QBrush>().color();
    };
    const auto overlap = [&](int row) {
        return model.data(model.index(row, 3), ClusterTableModel::OverlapRole).toDouble();
    };
    EXPECT_FALSE(model.data(model.index(0, 0), Qt::BackgroundRole).isValid());
    EXPECT_EQ(model.rowOfCluster(3), 2);
    EXPECT_EQ(model.clusterOfRow(2), 3u);
    EXPECT_EQ(model.rowOfCluster(4), -1);

    model.setOverlap({0.75, 0.0, 0.25});
    EXPECT_EQ(overlap(0), 0.75);
    EXPECT_EQ(overlap(1), 0.0);
    EXPECT_FALSE(model.data(model.index(1, 0), Qt::BackgroundRole).isValid());
    EXPECT_EQ(background(0).rgb(), coalesce::views::kOverlapColour.rgb());
    EXPECT_GT(background(0).alphaF(), background(2).alphaF()); // the larger share, the stronger
    EXPECT_TRUE(model.data(model.index(0, 5), Qt::ToolTipRole).toString().contains("75.0 %"));

    model.setBrushedClusters({3});
    EXPECT_EQ(background(2), coalesce::views::kHoverColour); // the brush over the shade
    EXPECT_EQ(background(0).rgb(), coalesce::views::kOverlapColour.rgb());

    model.show(coalesce::tests::handBuiltClusterRun(), 0); // another frame: neither stays
    EXPECT_FALSE(model.data(model.index(0, 0), Qt::BackgroundRole).isValid());
    EXPECT_EQ(overlap(0), 0.0);
}
