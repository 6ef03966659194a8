#include "model/io/IndexCache.h"

#include "model/data/Error.h"
#include "tests/support/FileBytes.h"

#include <QTemporaryDir>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>

namespace coalesce::model::io {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kFormat = "test-format";

std::string readFile(const fs::path& path) {
    return coalesce::tests::readFileBytes(path);
}

void writeFile(const fs::path& path, const std::string& bytes) {
    coalesce::tests::writeFileBytes(path, bytes);
}

void appendFile(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::app) << bytes;
}

void expectSameIndex(const FrameIndex& a, const FrameIndex& b) {
    EXPECT_EQ(a.indexedBytes, b.indexedBytes);
    EXPECT_EQ(a.indexedLines, b.indexedLines);
    EXPECT_EQ(a.trailingProblem, b.trailingProblem);
    ASSERT_EQ(a.frames.size(), b.frames.size());
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
        EXPECT_EQ(a.frames[i].offset, b.frames[i].offset) << i;
        EXPECT_EQ(a.frames[i].length, b.frames[i].length) << i;
        EXPECT_EQ(a.frames[i].firstLine, b.frames[i].firstLine) << i;
        EXPECT_EQ(a.frames[i].timestep, b.frames[i].timestep) << i;
        EXPECT_EQ(a.frames[i].particleCount, b.frames[i].particleCount) << i;
    }
}

class IndexCacheTest : public ::testing::Test {
protected:
    IndexCacheTest() : cache_(root() / "index") {
        std::string text;
        for (int i = 0; i < 2000; ++i)
            text += "line " + std::to_string(i) + "\n";
        writeFile(data(), text);
        // Three frames over the first 9000 bytes; what follows is an incomplete frame.
        index_.frames = {
            {0, 3000, 1, 100, 10}, {3000, 3000, 301, 200, 10}, {6000, 3000, 601, 300, 11}};
        index_.indexedBytes = 9000;
        index_.indexedLines = 900;
        index_.trailingProblem = "data.txt:901: the last frame is incomplete";
    }

    fs::path root() const { return fs::path(dir_.path().toStdString()); }
    fs::path data() const { return root() / "data.txt"; }
    std::string key() const { return fs::canonical(data()).string(); }

    void store() {
        const RandomAccessFile file(data().string());
        cache_.store(file, IndexCache::stateOf(file), key(), kFormat, index_);
    }
    IndexCache::Lookup lookup(std::string_view format = kFormat) const {
        const RandomAccessFile file(data().string());
        return cache_.lookup(file, key(), format);
    }
    fs::path cacheFile() const { return cache_.cacheFileFor(key(), kFormat); }
    // Later than any mtime the file had: appends within one clock tick keep the mtime.
    void touchLater() {
        fs::last_write_time(data(), fs::last_write_time(data()) + std::chrono::seconds(2));
    }

    QTemporaryDir dir_;
    IndexCache cache_;
    FrameIndex index_;
};

TEST_F(IndexCacheTest, StoredIndexIsFoundForTheUnchangedFile) {
    store();
    const IndexCache::Lookup found = lookup();
    EXPECT_EQ(found.outcome, IndexCache::Outcome::Current);
    EXPECT_EQ(found.reason, "");
    expectSameIndex(found.index, index_);
}

TEST_F(IndexCacheTest, NoCacheFileIsMissingWithoutAReason) {
    const IndexCache::Lookup found = lookup();
    EXPECT_EQ(found.outcome, IndexCache::Outcome::Missing);
    EXPECT_EQ(found.reason, "");
}

TEST_F(IndexCacheTest, AnotherFormatDoesNotShareTheIndex) {
    store();
    EXPECT_EQ(lookup("other-format").outcome, IndexCache::Outcome::Missing);
    EXPECT_NE(cache_.cacheFileFor(key(), "other-format"), cacheFile());
}

TEST_F(IndexCacheTest, AppendedBytesAreGrowthOfTheCachedIndex) {
    store();
    appendFile(data(), "more lines\nand more\n");
    touchLater();
    const IndexCache::Lookup found = lookup();
    EXPECT_EQ(found.outcome, IndexCache::Outcome::Grown);
    expectSameIndex(found.index, index_);
}

TEST_F(IndexCacheTest, GrowthWithinTheSameClockTickStillCounts) {
    store();
    const auto mtime = fs::last_write_time(data());
    appendFile(data(), "more lines\n");
    fs::last_write_time(data(), mtime);
    EXPECT_EQ(lookup().outcome, IndexCache::Outcome::Grown);
}

TEST_F(IndexCacheTest, AChangeJustBeforeTheIndexedEndForcesARescan) {
    store();
    std::string text = readFile(data());
    text[index_.indexedBytes - 10] = '#';
    writeFile(data(), text + "appended\n");
    touchLater();
    const IndexCache::Lookup found = lookup();
    EXPECT_EQ(found.outcome, IndexCache::Outcome::Missing);
    EXPECT_NE(found.reason.find("content changed"), std::string::npos) << found.reason;
}

TEST_F(IndexCacheTest, AChangeAtTheStartWithTheSameSizeAndMtimeForcesARescan) {
    store();
    const auto mtime = fs::last_write_time(data());
    std::string text = readFile(data());
    text[3] = '#';
    writeFile(data(), text);
    fs::last_write_time(data(), mtime);
    EXPECT_EQ(lookup().outcome, IndexCache::Outcome::Missing);
}

TEST_F(IndexCacheTest, ANewerMtimeWithTheSameSizeForcesARescan) {
    store();
    touchLater();
    const IndexCache::Lookup found = lookup();
    EXPECT_EQ(found.outcome, IndexCache::Outcome::Missing);
    EXPECT_NE(found.reason.find("modified"), std::string::npos) << found.reason;
}

TEST_F(IndexCacheTest, AShorterFileForcesARescan) {
    store();
    writeFile(data(), readFile(data()).substr(0, 5000));
    EXPECT_EQ(lookup().outcome, IndexCache::Outcome::Missing);
}

TEST_F(IndexCacheTest, EveryDamagedByteOfTheCacheFileIsNoticed) {
    store();
    const std::string good = readFile(cacheFile());
    for (std::size_t i = 0; i < good.size(); ++i) {
        std::string bad = good;
        bad[i] = static_cast<char>(bad[i] ^ 0x20);
        writeFile(cacheFile(), bad);
        const IndexCache::Lookup found = lookup();
        ASSERT_EQ(found.outcome, IndexCache::Outcome::Missing) << "byte " << i;
        ASSERT_NE(found.reason, "") << "byte " << i;
    }
}

TEST_F(IndexCacheTest, ATruncatedCacheFileIsIgnored) {
    store();
    const std::string good = readFile(cacheFile());
    for (std::size_t length = 0; length < good.size(); ++length) {
        writeFile(cacheFile(), good.substr(0, length));
        ASSERT_EQ(lookup().outcome, IndexCache::Outcome::Missing) << "length " << length;
    }
}

TEST_F(IndexCacheTest, ACacheFileOfAnotherVersionIsIgnored) {
    store();
    std::string bytes = readFile(cacheFile());
    bytes[8] = 99; // the version follows the 8-byte magic
    writeFile(cacheFile(), bytes);
    const IndexCache::Lookup found = lookup();
    EXPECT_EQ(found.outcome, IndexCache::Outcome::Missing);
    EXPECT_NE(found.reason.find("version 99"), std::string::npos) << found.reason;
}

TEST_F(IndexCacheTest, ForeignBytesInTheCacheFileAreIgnored) {
    fs::create_directories(cacheFile().parent_path());
    writeFile(cacheFile(), std::string(100000, '\xff'));
    EXPECT_EQ(lookup().outcome, IndexCache::Outcome::Missing);
}

TEST_F(IndexCacheTest, StoreReplacesTheCacheFileAndLeavesNoTemporaryFile) {
    store();
    index_.frames.pop_back();
    index_.indexedBytes = 6000;
    index_.trailingProblem.reset();
    store();
    expectSameIndex(lookup().index, index_);
    EXPECT_EQ(
        std::distance(fs::directory_iterator(cacheFile().parent_path()), fs::directory_iterator()),
        1);
}

TEST_F(IndexCacheTest, StoreIntoAnUnusableDirectoryIsAnErrorNamingTheCacheFile) {
    writeFile(root() / "not-a-folder", "x");
    const IndexCache blocked(root() / "not-a-folder");
    const RandomAccessFile file(data().string());
    try {
        blocked.store(file, IndexCache::stateOf(file), key(), kFormat, index_);
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_EQ(error.context().file, blocked.cacheFileFor(key(), kFormat).string());
    }
}

} // namespace
} // namespace coalesce::model::io
