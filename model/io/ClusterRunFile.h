#pragma once
// The results file of one cluster run (`coalesce analyze --out`, reopened by the GUI): the whole
// ClusterRun plus a stamp of the trajectory it was computed from, so a stale file is recomputed,
// never trusted. Writes are atomic; reading checks every byte (checksums, counts, ranges) and
// refuses a newer, damaged or truncated file with an Error naming file, byte offset and field.
// Free functions, no state: thread-safe for different files.
//
// Byte layout, format version 4 (integers and floats little-endian, doubles bit for bit).
// Version 3 lacked the mean-first-passage-time rate and the clusters' spanning axes, version 2
// also the flow groups' mean positions, version 1 also stored each cluster's gyration tensor
// and a second copy of its centre; their files are refused with a request to compute again (a
// session recomputes them from its spec).
//
// Fixed header, 28 bytes
//   0   8 B   magic "COALRUN\0"
//   8   u32   format version (4); read before anything else, so a newer file says so
//   12  u32   JSON header length H (at most 16 MiB)
//   16  u64   file length in bytes (a shorter file was truncated)
//   24  u32   CRC-32 (zlib) of bytes 0..23 followed by the H bytes of the JSON header
// JSON header, at byte 28, UTF-8:
//   {"format": "Coalesce cluster run",
//    "run": {"name", "kind", "parameters", "title", "molecules", "observableParameters",
//            "trajectoryPath"},                     (ClusterRunInfo)
//    "trajectory": {"path", "absolutePath", "bytes", "modificationTimeNs", "frames"},
//    "counts": {"frames": F, "tracks": T, "events": E, "flowGroups": G}}
// Six sections follow, contiguous, in this order; K_f is the cluster count of frame f, known
// from the labels section, which is why the sections after it carry no per-frame counts:
//   TIME  F × i64 timesteps, strictly increasing
//   LABL  per frame: u8 ID set (1: a new set follows, 0: the previous frame's IDs; frame 0
//         has 1), [u64 N, N × i64 particle IDs ascending], u32 K_f, u64 B, B bytes of
//         ClusterLabelSeries' varint (gap, label) stream
//   PROP  per frame K_f records of 141 bytes, for clusters 1..K_f: u32 size, f64 mass,
//         3 f64 centre, f64 radius of gyration, 9 f64 ellipsoid axes (column-major),
//         3 f64 radii, u8 spanning axes (bit a: cell axis a, 0..7)
//   TRAK  T tracks: u64 first frame, u64 length L ≥ 1, L × u32 sizes; then per frame K_f ×
//         u32 track of cluster k (the track exists at that frame); then E events: u64 frame,
//         u8 kind (TrackEventKind 0..4), u64 n, n × u32 from-tracks, u64 m, m × u32 to-tracks
//         (sorted)
//   FLOW  G groups, sorted by (from track, from frame, to track, to frame): u32 from track,
//         u64 from frame, u32 to track, u64 to frame (> from frame), u64 n, n × i64 member
//         IDs ascending, 3 f64 mean position at the from frame, 3 f64 at the to frame
//         (FlowGroupPlace); then per track 4 × L u32 (to tracks, evaporated, from tracks,
//         condensed) over the track's span
//   OBSV  u64 threshold; per frame: i64 timestep, f64 time, u64 D, D × (u32 size, u32
//         clusters) ascending by size, u32 clusters at threshold, u32 largest cluster;
//         nucleation rate: u8 found, u64 first frame, u64 last frame, f64 slope, volume,
//         rate, r², unit and window rule as (u64 length, UTF-8 bytes); critical size:
//         u8 found, f64 size, u64 S, S × (u32 size, grew, unchanged, shrank) ascending;
//         MFPT rate: u8 found, u64 P, P × (u32 size n = 1..P, f64 τ(n) non-decreasing), u32 first
//         size, u32 last size, f64 τ_J, c, n*, volume, rate, r², unit and window rule as text
// Section table, the last 148 bytes: per section (in the order above) u32 tag, u32 CRC-32 of
// its bytes, u64 offset, u64 length; then u32 CRC-32 of those 144 bytes.
// Every byte is thus under a checksum whose range is itself checksummed: any single changed
// byte is refused.

#include "model/data/ClusterRun.h"

#include <cstdint>
#include <memory>
#include <string>

namespace coalesce::model::io {

// Which trajectory file, in which state, a run was computed from.
struct TrajectoryStamp {
    std::string path;         // as the user gave it
    std::string absolutePath; // canonical, symbolic links resolved
    std::uint64_t bytes = 0;
    std::int64_t modificationTimeNs = 0; // since the Unix epoch
    std::size_t frameCount = 0;

    bool operator==(const TrajectoryStamp&) const = default;
    // Empty when `current` (the stamp of the trajectory open now) is the same file in the
    // same state; otherwise, for people, what the results were computed for and what differs.
    std::string describeMismatch(const TrajectoryStamp& current) const;
    bool matches(const TrajectoryStamp& current) const { return describeMismatch(current).empty(); }
};

// The stamp of the file at `path` now; throws Error when it cannot be inspected.
TrajectoryStamp stampOf(const std::string& path, std::size_t frameCount);

struct ClusterRunFileContents {
    std::shared_ptr<const ClusterRun> run;
    TrajectoryStamp stamp;
};

inline constexpr std::uint32_t kClusterRunFileVersion = 4;

// Writes atomically: on any Error (naming `path`) an existing file at `path` is unchanged and
// no temporary file is left.
void writeClusterRunFile(const ClusterRun& run, const TrajectoryStamp& stamp,
                         const std::string& path);
// Reads and checks the whole file; throws Error naming `path`, the byte offset and the field.
// Holds at most the run plus the bytes of one section in memory.
ClusterRunFileContents readClusterRunFile(const std::string& path);

} // namespace coalesce::model::io
