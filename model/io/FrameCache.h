#pragma once
// Frame streaming (thesis §2.2.2, ARCHITECTURE.md §3): keeps as many frames as fit in a memory
// budget, prefetches on a loader thread in the play direction, evicts the frame farthest
// from the play head. Frames handed out stay alive as long as the caller holds them.
// All member functions are thread-safe. Destruction stops the loader promptly.
//
// The budget counts the frames the cache holds; a frame a caller still holds after its
// eviction is the caller's memory. At least one frame is held even when it alone
// exceeds the budget. get() reads a missing frame on the calling thread (so several
// readers work in parallel and never queue behind prefetching) and keeps it only if it
// is closer to the play head than what it would displace; nearest() leaves the read to
// the loader.

#include "model/data/FrameSource.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace coalesce::model::io {

class FrameCache {
public:
    struct Options {
        std::size_t budgetBytes = defaultBudgetBytes();
        // Initial play head and direction (see setPlayHead) and looping (see setLoop).
        std::size_t playHead = 0;
        int direction = +1;
        bool loop = false;
    };
    struct Stats {
        std::size_t framesLoaded = 0; // currently held by the cache
        std::size_t bytesHeld = 0;
        std::uint64_t loads = 0; // frames read from the source so far
        std::uint64_t evictions = 0;
    };

    // A quarter of physical memory.
    static std::size_t defaultBudgetBytes();

    FrameCache(std::shared_ptr<const FrameSource> source, Options options);
    // Returns once the loader has stopped: a frame read in progress finishes, no new
    // one starts, and no frame-loaded callback runs after the destructor began.
    ~FrameCache();
    FrameCache(const FrameCache&) = delete;
    FrameCache& operator=(const FrameCache&) = delete;

    std::size_t frameCount() const;

    // Blocks until frame `index` is loaded. Rethrows the Error of reading that frame
    // (also one the loader met while prefetching it; the next get() reads again).
    std::shared_ptr<const ParticleFrame> get(std::size_t index);
    // Returns at once: frame `index` if loaded, else the loaded frame closest to it,
    // else nullptr. Asks the loader for `index`, and keeps that frame (the one on
    // screen) from eviction until the next nearest() or a new play head.
    std::shared_ptr<const ParticleFrame> nearest(std::size_t index);

    // Where playback is and which way it goes (+1 forward, -1 backward, 0 paused):
    // steers prefetching and eviction. Paused prefetches both ways, nearest first.
    void setPlayHead(std::size_t index, int direction);
    // Whether playback wraps around at the ends, so the frames after the wrap count as
    // close ahead of the play head rather than far behind it.
    void setLoop(bool loop);
    void setBudgetBytes(std::size_t budgetBytes);
    std::size_t budgetBytes() const;

    // Called on the loader thread after it has loaded a frame or failed to (then
    // takeLoaderError() has the message), e.g. to post a queued repaint or error report to
    // the GUI thread; not for frames get() reads on its caller's thread.
    void setLoadFinishedCallback(std::function<void(std::size_t index)> callback);
    // The last error of the loader thread not yet taken (prefetch failures).
    std::optional<std::string> takeLoaderError();

    Stats stats() const;
    // The frames held now, ascending (e.g. for a timeline that shows what is cached).
    std::vector<std::size_t> loadedFrames() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace coalesce::model::io
