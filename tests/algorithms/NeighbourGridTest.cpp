// NeighbourGrid against brute-force O(N²) minimum-image enumeration.
#include "algorithms/NeighbourGrid.h"

#include "model/data/Error.h"

#include <gtest/gtest.h>
#include <random>
#include <set>
#include <tuple>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

// Shortest image by trying every neighbouring image (independent of the grid's rounding).
glm::dvec3 bruteMinimumImage(const model::Box& box, const glm::dvec3& delta) {
    glm::dvec3 best = delta;
    for (int a = -2; a <= 2; ++a)
        for (int b = -2; b <= 2; ++b)
            for (int c = -2; c <= 2; ++c) {
                const glm::ivec3 n(a, b, c);
                bool allowed = true;
                for (int k = 0; k < 3; ++k)
                    allowed = allowed && (n[k] == 0 || box.periodic(k));
                if (!allowed)
                    continue;
                const glm::dvec3 d = delta - box.cell() * glm::dvec3(n);
                if (glm::dot(d, d) < glm::dot(best, best))
                    best = d;
            }
    return best;
}

// Random points, some slightly outside the box as LAMMPS leaves them.
std::vector<glm::dvec3> randomPoints(const model::Box& box, std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.01, 1.01);
    std::vector<glm::dvec3> points;
    for (std::size_t i = 0; i < n; ++i)
        points.push_back(box.toCartesian({u(rng), u(rng), u(rng)}));
    return points;
}

// Every pair the visitor hands over, checked against brute force: each pair once, i < j, and
// r² and delta bit for bit those of Box::minimumImage (the criteria's results must not move).
void expectVisitorFindsTheBruteForcePairs(const model::Box& box,
                                          const std::vector<glm::dvec3>& points, double cutoff,
                                          unsigned threads) {
    const NeighbourGrid grid(box, points, cutoff, "test");
    const unsigned workers = grid.threadCount(threads);
    // Fewer only where the grid has fewer rows of cells than threads to hand out.
    EXPECT_TRUE(workers >= 1 && workers <= threads);
    std::vector<std::vector<NeighbourPair>> perThread(workers);
    grid.forEachPair(
        [&](unsigned thread, std::span<const NeighbourPair> batch) {
            ASSERT_LT(thread, workers);
            perThread[thread].insert(perThread[thread].end(), batch.begin(), batch.end());
        },
        threads);
    std::set<std::pair<std::uint32_t, std::uint32_t>> found;
    for (const auto& part : perThread)
        for (const NeighbourPair& p : part) {
            ASSERT_LT(p.i, p.j);
            EXPECT_TRUE(found.emplace(p.i, p.j).second)
                << "pair listed twice " << p.i << " " << p.j;
            const glm::dvec3 image = box.minimumImage(points[p.j] - points[p.i]);
            EXPECT_EQ(p.delta, image) << p.i << " " << p.j;
            EXPECT_EQ(p.r2, glm::dot(image, image));
            const glm::dvec3 expected = bruteMinimumImage(box, points[p.j] - points[p.i]);
            EXPECT_NEAR(glm::length(p.delta - expected), 0.0, 1e-9);
        }
    std::size_t expectedCount = 0;
    for (std::uint32_t i = 0; i < points.size(); ++i)
        for (std::uint32_t j = i + 1; j < points.size(); ++j) {
            const glm::dvec3 d = bruteMinimumImage(box, points[j] - points[i]);
            if (glm::dot(d, d) < cutoff * cutoff) {
                ++expectedCount;
                EXPECT_TRUE(found.count({i, j})) << "missing pair " << i << " " << j;
            }
        }
    EXPECT_EQ(found.size(), expectedCount);
    EXPECT_GT(expectedCount, 100u); // the case exercises the search
}

void expectSameAsBruteForce(const model::Box& box, double cutoff, unsigned seed) {
    const auto points = randomPoints(box, 1500, seed);
    for (const unsigned threads : {1u, 2u})
        expectVisitorFindsTheBruteForcePairs(box, points, cutoff, threads);
    // pairs() gives the same pairs in the same order for any number of threads.
    const NeighbourGrid grid(box, points, cutoff, "test");
    const auto serial = grid.pairs(1), parallel = grid.pairs(3);
    ASSERT_EQ(serial.size(), parallel.size());
    for (std::size_t k = 0; k < serial.size(); ++k)
        EXPECT_TRUE(serial[k].i == parallel[k].i && serial[k].j == parallel[k].j &&
                    serial[k].r2 == parallel[k].r2);
}

const model::Box kTriclinic(glm::dvec3(-1.0, 2.0, 0.5),
                            glm::dmat3(glm::dvec3(10, 0, 0), glm::dvec3(3, 9, 0),
                                       glm::dvec3(-2.5, 4, 8)),
                            {true, true, true});

} // namespace

TEST(NeighbourGridTest, OrthogonalPeriodicBoxFindsExactlyTheBruteForcePairs) {
    expectSameAsBruteForce(model::Box::orthogonal({0, 0, 0}, {12, 10, 9}, {true, true, true}), 1.3,
                           1);
}

TEST(NeighbourGridTest, OrthogonalPartlyPeriodicBoxFindsExactlyTheBruteForcePairs) {
    expectSameAsBruteForce(model::Box::orthogonal({0, 0, 0}, {12, 10, 9}, {true, false, true}), 1.3,
                           2);
    expectSameAsBruteForce(model::Box::orthogonal({0, 0, 0}, {12, 10, 9}, {false, false, false}),
                           1.3, 3);
}

TEST(NeighbourGridTest, TriclinicPeriodicBoxFindsExactlyTheBruteForcePairs) {
    expectSameAsBruteForce(kTriclinic, 1.4, 4);
}

TEST(NeighbourGridTest, TriclinicPartlyPeriodicBoxFindsExactlyTheBruteForcePairs) {
    const model::Box box(kTriclinic.origin(), kTriclinic.cell(), {false, true, true});
    expectSameAsBruteForce(box, 1.4, 5);
}

TEST(NeighbourGridTest, CutOffNearHalfTheBoxUsesFewCellsAndStillFindsEveryPair) {
    expectSameAsBruteForce(model::Box::orthogonal({0, 0, 0}, {6, 6, 5}, {true, true, true}), 2.45,
                           6);
}

TEST(NeighbourGridTest, ThreeCellsPerPeriodicAxisPairEveryCellWithBothNeighboursOnce) {
    // The smallest grid on which a periodic row wraps: its first and last cells are neighbours.
    expectSameAsBruteForce(model::Box::orthogonal({0, 0, 0}, {4.2, 4.2, 4.2}, {true, true, true}),
                           1.35, 7);
    expectSameAsBruteForce(model::Box::orthogonal({0, 0, 0}, {4.2, 4.2, 4.2}, {true, false, true}),
                           1.35, 8);
}

TEST(NeighbourGridTest, SparseVapourWithDenseDropletFindsExactlyTheBruteForcePairs) {
    // Like a nucleation frame: most cells empty, a few crowded.
    const auto box = model::Box::orthogonal({0, 0, 0}, {30, 30, 30}, {true, true, true});
    auto points = randomPoints(box, 700, 9);
    std::mt19937 rng(10);
    std::normal_distribution<double> blob(0.0, 1.2);
    for (int k = 0; k < 800; ++k)
        points.push_back(box.wrap({29.5 + blob(rng), 15 + blob(rng), 0.5 + blob(rng)}));
    for (const unsigned threads : {1u, 2u})
        expectVisitorFindsTheBruteForcePairs(box, points, 1.5, threads);
}

TEST(NeighbourGridTest, RefusesACutOffAboveHalfTheShortestPeriodicHeight) {
    const auto box = model::Box::orthogonal({0, 0, 0}, {10, 10, 4}, {true, true, true});
    const std::vector<glm::dvec3> points{{1, 1, 1}};
    try {
        NeighbourGrid(box, points, 2.1, "run.dump");
        FAIL() << "no error";
    } catch (const model::Error& e) {
        EXPECT_NE(e.message().find("half the periodic box height"), std::string::npos);
        EXPECT_EQ(e.context().file, "run.dump");
    }
    // The same cut-off is fine when the short axis is not periodic.
    const auto open = model::Box::orthogonal({0, 0, 0}, {10, 10, 4}, {true, true, false});
    EXPECT_NO_THROW(NeighbourGrid(open, points, 2.1, "run.dump"));
}

TEST(NeighbourGridTest, RefusesNonPositiveCutOffAndNonFinitePositions) {
    const auto box = model::Box::orthogonal({0, 0, 0}, {10, 10, 10}, {true, true, true});
    const std::vector<glm::dvec3> points{{1, 1, 1}, {1, std::nan(""), 1}};
    EXPECT_THROW(NeighbourGrid(box, std::span(points).first(1), 0.0, "x"), model::Error);
    EXPECT_THROW(NeighbourGrid(box, points, 1.0, "x"), model::Error);
}
