// The detector API: ACF channel pyramid + soft cascade + NMS over one frame.
//
// USAGE
//   DetectorModel model;                       // a view of the blob; the blob bytes must outlive it
//   if (model.open(blob, blob_size) != Status::kOk) puts(model.error());
//   std::size_t bytes = Detector::arena_bytes(model, 640, 480);   // known before anything runs
//   std::vector<std::uint8_t> buffer(bytes);                      // or a static array
//   Detector det;
//   det.init(model, 640, 480, buffer.data(), buffer.size());
//   Detections found;
//   det.detect(frame, &found);      // any frame up to 640x480; no heap allocation, ever
//   for (int i = 0; i < found.count; ++i) use(found.items[i]);   // valid until the next detect()
//
// Boxes follow the toolbox's convention (0-based continuous pixels, top-left corner, box size
// = model size / scale; see tests/golden/README.md), scores are cascade sums, sorted by score.
// A detector bundle (detector_model.h) computes one pyramid, runs every member's cascade over
// every level its window fits, maps each passing window to the upper-body square with the
// member's calibrated score (Detection::member, Detection::source keep where it came from)
// and runs one NMS over all members' boxes.
//
// THREADS: a Detector owns mutable working memory (pyramid, candidate lists), so one Detector
// object must be used by one thread at a time. To detect on several threads, give each its own
// Detector (and arena); they may share one DetectorModel and blob, which are read-only.
// The kernels' ISA is the one active (simd/isa.h) when detect() runs.
//
// WORKER POOL: the engine owns no threads, but one detect() can use the caller's. Size the
// detector for it (DetectorLimits::max_workers = the pool's concurrency, at arena_bytes() and
// init()) and hand it the hook (set_worker_pool(), worker_pool.h). detect() then splits the
// pyramid in two (its first exact octave with its levels, and the rest: Pyramid's LANES) and the
// cascade scans of every (member, level) over max_workers lanes, and merges the candidates in
// the one-thread order: the detections are identical, in the same order, to a detector without
// a pool. Each lane has its own scratch in the arena: at 640x480 with the default max_candidates,
// +5.4 MB for the second worker (4.8 MB of it the pyramid's second lane) and +0.65 MB (hit and
// candidate lists) for each further one, on AcfInria's 15.5 MB. Members on the general tree
// walk (trees neither flagged depth 2 nor complete of depth 3 or 4) scan their levels on the
// calling thread (their feature offsets are compiled per level into one table). Pose
// classification (engine/pose) stays on the caller's thread.
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine/channels/pyramid.h"
#include "engine/core/box.h"
#include "engine/core/image_view.h"
#include "engine/core/status.h"
#include "engine/core/worker_pool.h"
#include "engine/detect/detector_model.h"
#include "engine/detect/nms.h"
#include "platform/arena.h"
#include "simd/cascade_kernels.h"

namespace ubd {

struct DetectorLimits {
  // Windows that may pass the cascade in one frame (before NMS). A realistic model passes a
  // few hundred on a busy frame; exceeding the limit makes detect() return kOutputTooSmall.
  int max_candidates = 8192;
  // Most tasks detect() hands a worker pool at once (each needs its own scratch): 1 = the
  // calling thread only. At most kMaxWorkers. The pyramid uses at most 2 of them.
  int max_workers = 1;
  static constexpr int kMaxWorkers = 64;
  // false: every member on the general tree walk, even a depth-2 model or one of complete
  // depth-3/4 trees, which otherwise scan packed (the same detections; the walk is their
  // reference, for tests and benchmarks).
  bool packed_trees = true;
};

struct DetectOptions {
  bool nms = true;  // false: every window that passed the cascade (the toolbox with pNms.type 'none')
};

struct Detections {
  const Detection* items = nullptr;
  int count = 0;
};

class Detector {
 public:
  // Not copyable: a copy would share the arena blocks (a data race across threads).
  Detector() = default;
  Detector(const Detector&) = delete;
  Detector& operator=(const Detector&) = delete;

  // Exact arena bytes for `model` and frames up to max_width x max_height (alignment slack
  // included); 0 when the model is invalid or the size impossible. Besides the pyramid and the
  // candidate lists it holds one feature-offset table per pyramid level and bundle member (2^D - 1
  // offsets per depth-D tree: ~24 KB per level for AcfInria's 2048 depth-2 trees), so that no frame recompiles them.
  static std::size_t arena_bytes(const DetectorModel& model, int max_width, int max_height,
                                 const DetectorLimits& limits = DetectorLimits());

  Status init(const DetectorModel& model, int max_width, int max_height, Arena& arena,
              const DetectorLimits& limits = DetectorLimits());
  // Same, over a caller buffer of at least arena_bytes().
  Status init(const DetectorModel& model, int max_width, int max_height, void* buffer, std::size_t bytes,
              const DetectorLimits& limits = DetectorLimits());

  // Detections into memory owned by the detector (valid until the next detect()).
  Status detect(const ImageView& frame, Detections* out, const DetectOptions& options = DetectOptions());
  // Detections copied into the caller's array; kOutputTooSmall (with *count = the number
  // found) when it holds fewer than found.
  Status detect(const ImageView& frame, Detection* out, int capacity, int* count,
                const DetectOptions& options = DetectOptions());

  // The worker pool detect() and rescan() hand their independent work to (worker_pool.h);
  // a pool with a null hook (the default) runs everything on the calling thread. The pool is
  // called with at most DetectorLimits::max_workers tasks. Takes effect at the next call.
  void set_worker_pool(const WorkerPool& pool) { pool_ = pool; }

  // Cascade and NMS again over the pyramid of the last successful detect() (same frame), e.g.
  // to time or compare the cascade kernels of several ISAs on identical channels.
  Status rescan(Detections* out, const DetectOptions& options = DetectOptions());

  bool ready() const { return ready_; }
  const DetectorModel& model() const { return model_; }
  const Pyramid& pyramid() const { return pyramid_; }
  // Milliseconds of the last detect() spent in the pyramid and in cascade + NMS.
  double last_pyramid_ms() const { return last_pyramid_ms_; }
  double last_cascade_ms() const { return last_cascade_ms_; }

 private:
  // Per member: its packed trees and feature-offset tables (the level planes' strides are the
  // same for every member, but each member's features index its own window).
  // Depth-2 models and models of complete depth-3/4 trees: level-independent packed trees, and one
  // offset table per pyramid level (levels keep their strides from frame to frame, so a table
  // is compiled once, not per frame: 2048 trees cost more to compile than the cascade spends on
  // a typical level). Levels past the last slot share it.
  struct OffsetSlot {
    int row_stride = -1;
    std::size_t channel_stride = 0;
  };
  struct MemberScan {
    int packed_depth = 0;  // D of a packed member, 0 on the general walk
    CascadeDepth2Tree* depth2_trees = nullptr;
    CascadeDepth3Tree* depth3_trees = nullptr;
    CascadeDepth4Tree* depth4_trees = nullptr;
    std::uint32_t* packed_offsets = nullptr;  // [offset_slot_count][(2^D - 1) * tree_count]
    OffsetSlot* offset_slots = nullptr;
    int offset_slot_count = 0;
    std::uint32_t* node_offsets = nullptr;  // general models (one level at a time)
    int compiled_row_stride = -1;
    std::size_t compiled_channel_stride = 0;
  };

  // Carves the detector's own blocks (not the pyramid's) from `arena`; the same code sizes
  // them on a measuring arena in arena_bytes().
  void layout_own(Arena& arena);
  // Feature offsets of a packed member's splits for a level's strides, from the level's cache
  // slot (compiled only when the slot last held other strides); nullptr when they do not fit 32 bits.
  const std::uint32_t* packed_offsets(int member, int level_index, const ConstChannelPlanes& planes);
  Status compile_general(int member, const ConstChannelPlanes& planes);
  // Scratch and output of one lane's cascade scans.
  struct ScanLane {
    CascadeHit* hits = nullptr;       // [hit_capacity_]
    Candidate* candidates = nullptr;  // [max_candidates] (lane 0 of a one-lane detector: candidates_)
  };
  // Where one (member, level) scan left its candidates when lanes share the scans out.
  struct ScanResult {
    int lane = 0;
    int begin = 0;
    int count = 0;
  };
  // Candidates of `member`'s windows on level level_index appended to out[*count...] (at most
  // `capacity`), using `hits` as scratch.
  Status scan_level(int member, int level_index, CascadeHit* hits, Candidate* out, int capacity, int* count);
  bool scans_can_split() const;
  // Every (member, level) scan over the pool's lanes, merged in the one-thread order.
  Status scan_in_lanes(int* candidate_count);
  Status scan_pyramid(Detections* out, const DetectOptions& options);

  DetectorModel model_;
  DetectorLimits limits_;
  int max_width_ = 0;
  int max_height_ = 0;
  Pyramid pyramid_;
  NmsParams nms_;

  // Working memory (arena): per-member tree tables, the level's hits, the frame's candidates.
  MemberScan scans_[DetectorModel::kMaxMembers];
  int hit_capacity_ = 0;
  int lane_count_ = 1;
  ScanLane lanes_[DetectorLimits::kMaxWorkers];
  ScanResult* scan_results_ = nullptr;  // [kMaxMembers * kMaxLevels] when lane_count_ > 1
  WorkerPool pool_;
  Candidate* candidates_ = nullptr;
  Detection* detections_ = nullptr;
  std::uint8_t* suppressed_ = nullptr;
  bool ready_ = false;
  bool have_pyramid_ = false;
  double last_pyramid_ms_ = 0;
  double last_cascade_ms_ = 0;
};

}  // namespace ubd
