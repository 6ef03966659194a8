// labels.csv written frame by frame: rows by ascending ID whatever the frame's order, the
// ID order helper it relies on, and nothing left behind without commit().
#include "model/io/LabelsCsvWriter.h"

#include "model/data/Error.h"

#include <QTemporaryDir>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace coalesce;

namespace {

std::string contents(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

TEST(ParticleIdOrderTest, AscendingIdsNeedNoPermutationAndOthersAreSorted) {
    const std::vector<std::int64_t> sorted{-5, 1, 7, 100};
    EXPECT_TRUE(model::ascendingIdOrder(sorted, "frame 0").order.empty());
    const model::ParticleIdOrder identity = model::ascendingIdOrder(sorted, "frame 0");
    EXPECT_EQ(identity(2), 2u);

    const std::vector<std::int64_t> shuffled{7, -5, 100, 1};
    const model::ParticleIdOrder order = model::ascendingIdOrder(shuffled, "frame 0");
    EXPECT_EQ(order.order, (std::vector<std::uint32_t>{1, 3, 0, 2}));
}

TEST(ParticleIdOrderTest, ARepeatedIdIsAnErrorNamingItAndTheFrame) {
    for (const std::vector<std::int64_t>& ids :
         {std::vector<std::int64_t>{1, 2, 2, 3}, std::vector<std::int64_t>{9, 2, 5, 2}}) {
        try {
            model::ascendingIdOrder(ids, "frame 4");
            ADD_FAILURE() << "no error";
        } catch (const model::Error& e) {
            EXPECT_NE(std::string(e.what()).find("particle ID 2 appears twice in frame 4"),
                      std::string::npos)
                << e.what();
        }
    }
}

TEST(LabelsCsvWriterTest, RowsComeByFrameThenAscendingIdWhateverTheFrameOrder) {
    QTemporaryDir dir;
    const std::string folder = dir.path().toStdString();
    model::io::LabelsCsvWriter writer(folder);
    const std::vector<std::int64_t> first{3, 1, 2};
    writer.appendFrame(0, 100, first, model::ascendingIdOrder(first, "frame 0"),
                       model::ClusterLabels::fromLabels({1, 0, 1}, 1));
    // Already ascending: the identity order.
    const std::vector<std::int64_t> second{-4, 1, 2, 3};
    writer.appendFrame(1, -200, second, {}, model::ClusterLabels::fromLabels({2, 0, 2, 1}, 2));
    writer.commit();
    EXPECT_EQ(contents(folder + "/labels.csv"), "frame,timestep,id,cluster\n"
                                                "0,100,1,0\n"
                                                "0,100,2,1\n"
                                                "0,100,3,1\n"
                                                "1,-200,-4,2\n"
                                                "1,-200,1,0\n"
                                                "1,-200,2,2\n"
                                                "1,-200,3,1\n");
}

TEST(LabelsCsvWriterTest, MismatchedLabelsAreRefusedAndNoTableAppearsWithoutCommit) {
    QTemporaryDir dir;
    const std::string folder = dir.path().toStdString();
    {
        model::io::LabelsCsvWriter writer(folder);
        const std::vector<std::int64_t> ids{1, 2};
        EXPECT_THROW(writer.appendFrame(0, 0, ids, {}, model::ClusterLabels::fromLabels({1}, 1)),
                     model::Error);
    }
    EXPECT_TRUE(QDir(dir.path()).isEmpty());
}

// A frame larger than the writer's block (1 MiB) goes out in pieces, row boundaries intact.
TEST(LabelsCsvWriterTest, AFrameLargerThanOneBlockIsWrittenWhole) {
    QTemporaryDir dir;
    const std::string folder = dir.path().toStdString();
    constexpr std::size_t n = 200000; // ~27 bytes a row: over 5 MB
    std::vector<std::int64_t> ids(n);
    std::vector<std::uint32_t> labels(n);
    for (std::size_t i = 0; i < n; ++i) {
        ids[i] = std::int64_t(n - i); // descending: the order permutes every row
        labels[i] = std::uint32_t(i % 7 == 0 ? 1 : 0);
    }
    model::io::LabelsCsvWriter writer(folder);
    writer.appendFrame(3, 123456789, ids, model::ascendingIdOrder(ids, "frame 3"),
                       model::ClusterLabels::fromLabels(labels, 1));
    writer.commit();
    std::ifstream in(folder + "/labels.csv");
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "frame,timestep,id,cluster");
    std::size_t rows = 0;
    while (std::getline(in, line)) {
        ++rows;
        const std::int64_t id = std::int64_t(rows);
        const std::size_t i = n - std::size_t(id);
        ASSERT_EQ(line, "3,123456789," + std::to_string(id) + "," + std::to_string(labels[i]))
            << "row " << rows;
    }
    EXPECT_EQ(rows, n);
}
