#include "model/io/ParallelFrameReader.h"

#include "model/data/Error.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <gtest/gtest.h>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace coalesce::model::io {
namespace {

using namespace std::chrono_literals;

// Frames whose reads finish out of order (frame i takes i % 3 ms), with a timestep equal to
// the index; counts the frames alive and can fail or cancel at a chosen frame.
class FakeSource final : public FrameSource {
public:
    explicit FakeSource(std::size_t frames) : frames_(frames) {}

    std::size_t frameCount() const override { return frames_; }
    std::int64_t timestep(std::size_t index) const override {
        return static_cast<std::int64_t>(index);
    }
    std::size_t particleCount(std::size_t) const override { return 1; }

    std::shared_ptr<const ParticleFrame> readFrame(std::size_t index) const override {
        {
            std::lock_guard lock(mutex_);
            read_.insert(index);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(index % 3));
        if (index == failAt)
            throw Error("frame " + std::to_string(index) + " is damaged",
                        ErrorContext::atLine("fake.dump", 42, "x"));
        if (index == cancelAt && cancel) {
            cancel->cancel();
            std::this_thread::sleep_for(150ms); // longer than the reader's cancel poll
        }
        const int now = ++alive_;
        int seen = maxAlive_.load();
        while (now > seen && !maxAlive_.compare_exchange_weak(seen, now)) {
        }
        auto* frame = new ParticleFrame;
        frame->timestep = static_cast<std::int64_t>(index);
        return std::shared_ptr<const ParticleFrame>(frame, [this](const ParticleFrame* f) {
            --alive_;
            delete f;
        });
    }

    std::set<std::size_t> framesRead() const {
        std::lock_guard lock(mutex_);
        return read_;
    }
    int maxAlive() const { return maxAlive_.load(); }

    std::size_t failAt = SIZE_MAX;
    std::size_t cancelAt = SIZE_MAX;
    ProgressToken* cancel = nullptr;

private:
    std::size_t frames_;
    mutable std::mutex mutex_;
    mutable std::set<std::size_t> read_;
    mutable std::atomic<int> alive_{0};
    mutable std::atomic<int> maxAlive_{0};
};

ParallelFrameReader::Options withThreads(std::size_t threads) {
    ParallelFrameReader::Options options;
    options.threads = threads;
    return options;
}

TEST(ParallelFrameReaderTest, DeliversEveryFrameInOrderOnTheCallingThread) {
    FakeSource source(40);
    ProgressToken progress;
    std::vector<std::size_t> order;
    const auto caller = std::this_thread::get_id();
    ParallelFrameReader(source, withThreads(4))
        .run(progress, [&](std::size_t index, std::shared_ptr<const ParticleFrame> frame) {
            EXPECT_EQ(std::this_thread::get_id(), caller);
            EXPECT_EQ(frame->timestep, static_cast<std::int64_t>(index));
            order.push_back(index);
        });
    ASSERT_EQ(order.size(), 40u);
    for (std::size_t i = 0; i < order.size(); ++i)
        EXPECT_EQ(order[i], i);
    EXPECT_EQ(progress.total(), 40u);
    EXPECT_EQ(progress.done(), 40u);
}

TEST(ParallelFrameReaderTest, ARangeReadsOnlyItsFrames) {
    FakeSource source(30);
    ProgressToken progress;
    ParallelFrameReader::Options options = withThreads(3);
    options.first = 5;
    options.count = 10;
    std::vector<std::size_t> order;
    ParallelFrameReader(source, options).run(progress, [&](std::size_t index, auto) {
        order.push_back(index);
    });
    std::vector<std::size_t> expected(10);
    for (std::size_t i = 0; i < expected.size(); ++i)
        expected[i] = 5 + i;
    EXPECT_EQ(order, expected);
    EXPECT_EQ(source.framesRead(), std::set<std::size_t>(expected.begin(), expected.end()));
}

TEST(ParallelFrameReaderTest, FramesInFlightStayWithinTheWindow) {
    FakeSource source(60);
    ProgressToken progress;
    ParallelFrameReader::Options options = withThreads(3);
    options.maxInFlight = 4;
    // A slow consumer lets the workers run ahead as far as they may.
    ParallelFrameReader(source, options).run(progress, [&](std::size_t, auto) {
        std::this_thread::sleep_for(1ms);
    });
    EXPECT_LE(source.maxAlive(), 4);
    EXPECT_GE(source.maxAlive(), 2); // the workers did run ahead of the consumer
}

TEST(ParallelFrameReaderTest, TheFirstFailingFrameIsRethrownAfterTheFramesBeforeIt) {
    FakeSource source(50);
    source.failAt = 7;
    ProgressToken progress;
    std::vector<std::size_t> order;
    try {
        ParallelFrameReader(source, withThreads(4)).run(progress, [&](std::size_t index, auto) {
            order.push_back(index);
        });
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_EQ(error.message(), "frame 7 is damaged");
        EXPECT_EQ(error.context().line, 42);
    }
    EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6}));
}

TEST(ParallelFrameReaderTest, AConsumerExceptionStopsTheRun) {
    FakeSource source(100);
    ProgressToken progress;
    std::size_t consumed = 0;
    EXPECT_THROW(ParallelFrameReader(source, withThreads(2))
                     .run(progress,
                          [&](std::size_t index, auto) {
                              ++consumed;
                              if (index == 3)
                                  throw std::runtime_error("disk full");
                          }),
                 std::runtime_error);
    EXPECT_EQ(consumed, 4u);
    EXPECT_LT(source.framesRead().size(), 100u);
}

TEST(ParallelFrameReaderTest, CancellingFromTheConsumerStopsBeforeTheNextFrame) {
    FakeSource source(100);
    ProgressToken progress;
    std::vector<std::size_t> order;
    EXPECT_THROW(ParallelFrameReader(source, withThreads(2))
                     .run(progress,
                          [&](std::size_t index, auto) {
                              order.push_back(index);
                              if (index == 2)
                                  progress.cancel();
                          }),
                 Cancelled);
    EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(ParallelFrameReaderTest, CancellingWhileAFrameIsReadIsNoticedWithoutThatFrame) {
    FakeSource source(10);
    ProgressToken progress;
    source.cancelAt = 1;
    source.cancel = &progress;
    std::vector<std::size_t> order;
    // One frame in flight: frame 1 is read only once frame 0 was consumed, so the cancel comes
    // after it however the threads are scheduled (with more in flight it may come first).
    ParallelFrameReader::Options options = withThreads(1);
    options.maxInFlight = 1;
    EXPECT_THROW(ParallelFrameReader(source, options)
                     .run(progress, [&](std::size_t index, auto) { order.push_back(index); }),
                 Cancelled);
    EXPECT_EQ(order, (std::vector<std::size_t>{0}));
}

TEST(ParallelFrameReaderTest, ARangeBeyondTheEndIsAnError) {
    FakeSource source(5);
    ProgressToken progress;
    ParallelFrameReader::Options options;
    options.first = 3;
    options.count = 3;
    EXPECT_THROW(ParallelFrameReader(source, options).run(progress, [](std::size_t, auto) {}),
                 Error);
    options.first = 6;
    options.count = ParallelFrameReader::kAll;
    EXPECT_THROW(ParallelFrameReader(source, options).run(progress, [](std::size_t, auto) {}),
                 Error);
}

TEST(ParallelFrameReaderTest, AnEmptyRangeCallsNothing) {
    FakeSource source(5);
    ProgressToken progress;
    ParallelFrameReader::Options options = withThreads(3);
    options.first = 5;
    bool called = false;
    ParallelFrameReader(source, options).run(progress, [&](std::size_t, auto) { called = true; });
    EXPECT_FALSE(called);
    EXPECT_TRUE(source.framesRead().empty());
}

} // namespace
} // namespace coalesce::model::io
