// The artefact list's rows: one per artefact in rank order, the kind in words, the tracks as IDs,
// the score with what it means per kind; none without artefacts.
#include "views/ArtefactTableModel.h"

#include <gtest/gtest.h>
#include <memory>
#include <stdexcept>

using namespace coalesce;
using views::ArtefactTableModel;

namespace {

QString cell(const ArtefactTableModel& model, int row, int column) {
    return model.data(model.index(row, column)).toString();
}

} // namespace

TEST(ArtefactTableModelTest, OneRowPerArtefactInRankOrderWithTheScoreInWords) {
    ArtefactTableModel model;
    model.setArtefacts(std::make_shared<const model::Artefacts>(
        std::vector<model::Artefact>{{model::ArtefactKind::BoxSpanning, 7, {4}, 812.0},
                                     {model::ArtefactKind::Recondensation, 3, {1, 9}, 0.925},
                                     {model::ArtefactKind::Flicker, 12, {2, 5}, 6.0}},
        100));

    ASSERT_EQ(model.rowCount(), 3);
    EXPECT_EQ(model.columnCount(), ArtefactTableModel::ColumnCount);
    EXPECT_EQ(cell(model, 0, ArtefactTableModel::KindColumn), "Flicker");
    EXPECT_EQ(cell(model, 0, ArtefactTableModel::FrameColumn), "12");
    EXPECT_EQ(cell(model, 0, ArtefactTableModel::TracksColumn), "#2 #5");
    EXPECT_EQ(cell(model, 0, ArtefactTableModel::ScoreColumn), "6 molecules");
    EXPECT_EQ(cell(model, 1, ArtefactTableModel::KindColumn), "Recondensation");
    EXPECT_EQ(cell(model, 1, ArtefactTableModel::ScoreColumn), "92.5 % carried");
    EXPECT_EQ(cell(model, 2, ArtefactTableModel::KindColumn), "Box spanning");
    EXPECT_EQ(cell(model, 2, ArtefactTableModel::ScoreColumn), "size 812");
    EXPECT_EQ(model.artefact(2).tracks, (std::vector<std::uint32_t>{4}));
}

TEST(ArtefactTableModelTest, WithoutArtefactsThereAreNoRows) {
    ArtefactTableModel model;
    EXPECT_EQ(model.rowCount(), 0);
    EXPECT_THROW(model.artefact(0), std::out_of_range);
}
