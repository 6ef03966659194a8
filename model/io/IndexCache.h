#pragma once
// The on-disk cache of frame indices, one file per (trajectory file, format) in a
// directory: reopening skips the scan, and a file that grew is scanned only from where
// the last scan stopped. A cached index is used only while the file still matches it
// (size, mtime, checksums of its first bytes and of the bytes before the indexed end);
// a damaged, foreign, stale or other-version cache file is ignored, never trusted.
// Stores are atomic (temporary file + rename). Thread-safe: it holds only a path.

#include "model/io/FrameIndex.h"
#include "model/io/RandomAccessFile.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace coalesce::model::io {

class IndexCache {
public:
    // Bumped whenever the file layout or the meaning of a field changes, or when index()
    // refuses what it accepted before (2: LAMMPS dumps without IDs whose atom count changes).
    static constexpr std::uint32_t kVersion = 2;

    enum class Outcome {
        Missing, // nothing usable: scan the whole file
        Current, // the file is as it was indexed: `index` is complete
        Grown,   // bytes were appended to an unchanged prefix: extend `index`
                 // from its indexedBytes
    };
    struct Lookup {
        Outcome outcome = Outcome::Missing;
        FrameIndex index;
        std::string reason; // why an existing cache file was not used; empty otherwise
    };
    // Size and mtime of a file when its scan began: taking them before the scan makes
    // bytes appended during the scan count as growth at the next open.
    struct FileState {
        std::uint64_t size = 0;
        std::int64_t modificationTimeNs = 0;
    };
    static FileState stateOf(const RandomAccessFile& file);

    explicit IndexCache(std::filesystem::path directory);

    // `key` names the file (its canonical path), `formatKey` the format that indexed it.
    // Never throws for a bad cache file (Outcome::Missing with the reason); throws Error
    // only when `file` itself cannot be read.
    Lookup lookup(const RandomAccessFile& file, const std::string& key,
                  std::string_view formatKey) const;

    // Writes the index of `file` as it was when its scan began (`scanned`). Creates the
    // directory when needed; throws Error naming the cache file when it cannot write.
    void store(const RandomAccessFile& file, const FileState& scanned, const std::string& key,
               std::string_view formatKey, const FrameIndex& index) const;

    // Where the index of (`key`, `formatKey`) is kept.
    std::filesystem::path cacheFileFor(const std::string& key, std::string_view formatKey) const;

private:
    std::filesystem::path directory_;
};

} // namespace coalesce::model::io
