#include "engine/detect/detector.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "engine/channels/pyramid_scales.h"
#include "platform/clock.h"

namespace ubd {
namespace {

// Largest number of cells (hence windows) any pyramid level can have for frames up to
// max_w x max_h: the top level is the frame at scale 2^octave_up, plus padding, rounded up.
std::size_t max_level_cells(const PyramidConfig& p, int shrink, int max_w, int max_h) {
  const std::size_t up = std::size_t{1} << p.octave_up;
  const std::size_t cells_h = (max_h * up + shrink - 1) / shrink + 2 * p.pad_h / shrink + 1;
  const std::size_t cells_w = (max_w * up + shrink - 1) / shrink + 2 * p.pad_w / shrink + 1;
  return cells_h * cells_w;
}

// Window grid extent along one axis of a level with `cells` cells (the toolbox's
// ceil((cells*shrink - window + 1) / stride)); 0 when the window does not fit.
// Pixels the pyramid is sized beyond the caller's maximum, per axis. The toolbox's scale
// nudging (pyramid_scales.cpp) moves a scale by up to 0.75*shrink / short_side so that the
// short side lands on a multiple of shrink; the long side then grows by up to
// 0.75*shrink*long/short pixels, plus shrink/2 of rounding. A frame is scanned only when it
// holds the model (min_h x min_w), so a max_w x min_h frame is the worst case for the width
// and a min_w x max_h frame for the height. detect() still refuses frames above the maximum.
struct Headroom {
  int w, h;
};
Headroom pyramid_headroom(const DetectorModel& model, int max_w, int max_h) {
  const int shrink = model.channel_config().shrink;
  const PyramidConfig p = model.pyramid_config();
  const double nudge = 0.75 * shrink;
  const double aspect_w = std::max(1.0, static_cast<double>(max_w) / std::max(1, p.min_h));
  const double aspect_h = std::max(1.0, static_cast<double>(max_h) / std::max(1, p.min_w));
  return Headroom{shrink + static_cast<int>(std::ceil(nudge * aspect_w)),
                  shrink + static_cast<int>(std::ceil(nudge * aspect_h))};
}

int pyramid_lanes(const DetectorLimits& limits) { return std::min(limits.max_workers, Pyramid::kMaxLanes); }

// The depth of a member's packed scan: 2 for a model flagged depth 2 (the blob reader checked
// its trees), 3 or 4 when every tree is a complete tree of that depth in heap order (split n's
// children are 2n + 1 and 2n + 2, the 2^D leaves after the splits: the trainer's layout, which
// it exports with flag 0); 0 otherwise, the general walk (also a depth-2 model without the
// flag, which is how the tests run the walk on the toolbox's trees).
int packed_depth_of(const CascadeModel& model) {
  if (model.params().tree_depth == 2) return 2;
  const int k = model.nodes_per_tree();
  const int depth = k == 15 ? 3 : k == 31 ? 4 : 0;
  if (depth == 0) return 0;
  const int splits = (1 << depth) - 1;
  for (int t = 0; t < model.tree_count(); ++t) {
    const std::uint32_t* children = model.children() + static_cast<std::size_t>(t) * k;
    for (int n = 0; n < k; ++n)
      if (children[n] != (n < splits ? static_cast<std::uint32_t>(2 * n + 1) : 0u)) return 0;
  }
  return depth;
}

// Copies the thresholds, leaves and stage thresholds of a complete depth-D model into packed trees.
template <int D>
void pack_trees(const CascadeModel& model, CascadeTree<D>* trees) {
  constexpr int kSplits = CascadeTree<D>::kSplits;
  for (int t = 0; t < model.tree_count(); ++t) {
    const std::size_t base = static_cast<std::size_t>(t) * (2 * kSplits + 1);
    CascadeTree<D>& tree = trees[t];
    for (int n = 0; n < kSplits; ++n) tree.threshold[n] = model.thresholds()[base + n];
    for (int l = 0; l <= kSplits; ++l) tree.leaf[l] = model.values()[base + kSplits + l];
    tree.stage_threshold = model.stage_thresholds()[t];
  }
}

int windows_along(int cells, int shrink, int window, int stride) {
  const int room = cells * shrink - window + 1;
  return room <= 0 ? 0 : (room + stride - 1) / stride;
}

}  // namespace

std::size_t Detector::arena_bytes(const DetectorModel& model, int max_width, int max_height,
                                  const DetectorLimits& limits) {
  if (!model.valid() || max_width <= 0 || max_height <= 0 || limits.max_candidates <= 0 || limits.max_workers < 1 ||
      limits.max_workers > DetectorLimits::kMaxWorkers)
    return 0;
  const Headroom room = pyramid_headroom(model, max_width, max_height);
  if (max_width > std::numeric_limits<int>::max() - room.w || max_height > std::numeric_limits<int>::max() - room.h)
    return 0;
  const std::size_t pyramid_bytes = Pyramid::arena_bytes(
      model.channel_config(), model.pyramid_config(), max_width + room.w, max_height + room.h, pyramid_lanes(limits));
  if (pyramid_bytes == 0) return 0;
  // Our own blocks, laid out by the same code init() runs, on a measuring arena.
  Detector probe;
  probe.model_ = model;
  probe.limits_ = limits;
  probe.max_width_ = max_width;
  probe.max_height_ = max_height;
  Arena measuring;
  probe.layout_own(measuring);
  const std::size_t total = Arena::add(pyramid_bytes, measuring.used());
  return total == Arena::kImpossible ? 0 : total;
}

void Detector::layout_own(Arena& arena) {
  const Headroom room = pyramid_headroom(model_, max_width_, max_height_);
  const int shrink = model_.channel_config().shrink;
  // As many offset slots as the largest frame has levels (smaller frames have fewer), at least one.
  const int levels = pyramid_nominal_scale_count(max_height_ + room.h, max_width_ + room.w, shrink,
                                                 model_.pyramid_config());
  for (int m = 0; m < DetectorModel::kMaxMembers; ++m) scans_[m] = MemberScan();
  for (int m = 0; m < model_.member_count(); ++m) {
    const detector_blob::DetectorParams& p = model_.member(m).params();
    MemberScan& scan = scans_[m];
    scan.packed_depth = limits_.packed_trees ? packed_depth_of(model_.member(m)) : 0;
    if (scan.packed_depth != 0) {
      const std::size_t trees = static_cast<std::size_t>(p.tree_count);
      if (scan.packed_depth == 2) scan.depth2_trees = arena.allocate<CascadeDepth2Tree>(trees);
      if (scan.packed_depth == 3) scan.depth3_trees = arena.allocate<CascadeDepth3Tree>(trees);
      if (scan.packed_depth == 4) scan.depth4_trees = arena.allocate<CascadeDepth4Tree>(trees);
      scan.offset_slot_count = std::max(1, std::min(levels, PyramidConfig::kMaxLevels));
      scan.offset_slots = arena.allocate<OffsetSlot>(static_cast<std::size_t>(scan.offset_slot_count));
      const std::size_t splits = (std::size_t{1} << scan.packed_depth) - 1;
      scan.packed_offsets = arena.allocate<std::uint32_t>(static_cast<std::size_t>(scan.offset_slot_count) * splits *
                                                          trees);
    } else {
      scan.node_offsets = arena.allocate<std::uint32_t>(static_cast<std::size_t>(p.tree_count) * p.nodes_per_tree);
    }
  }
  // Members scan one level at a time, each from its own sub-rectangle of the shared planes:
  // the whole level bounds every member's window grid.
  const std::size_t cells = max_level_cells(model_.pyramid_config(), shrink, max_width_ + room.w, max_height_ + room.h);
  hit_capacity_ = cells > static_cast<std::size_t>(std::numeric_limits<int>::max()) ? std::numeric_limits<int>::max()
                                                                                    : static_cast<int>(cells);
  const std::size_t m = static_cast<std::size_t>(limits_.max_candidates);
  candidates_ = arena.allocate<Candidate>(m);
  // One lane scans straight into the frame's list; several each fill their own, merged after.
  lane_count_ = limits_.max_workers;
  for (int l = 0; l < lane_count_; ++l) {
    lanes_[l].hits = arena.allocate<CascadeHit>(static_cast<std::size_t>(hit_capacity_));
    lanes_[l].candidates = lane_count_ == 1 ? candidates_ : arena.allocate<Candidate>(m);
  }
  scan_results_ = lane_count_ == 1 ? nullptr
                                   : arena.allocate<ScanResult>(static_cast<std::size_t>(DetectorModel::kMaxMembers) *
                                                                PyramidConfig::kMaxLevels);
  detections_ = arena.allocate<Detection>(m);
  suppressed_ = arena.allocate<std::uint8_t>(m);
}

Status Detector::init(const DetectorModel& model, int max_width, int max_height, Arena& arena,
                      const DetectorLimits& limits) {
  ready_ = false;
  if (!model.valid()) return Status::kBadModel;
  if (max_width <= 0 || max_height <= 0) return Status::kBadImageSize;
  if (limits.max_candidates <= 0 || limits.max_workers < 1 || limits.max_workers > DetectorLimits::kMaxWorkers)
    return Status::kBadConfig;
  if (arena.measuring()) return Status::kNullPointer;
  model_ = model;
  limits_ = limits;
  max_width_ = max_width;
  max_height_ = max_height;
  const Headroom room = pyramid_headroom(model, max_width, max_height);
  if (max_width > std::numeric_limits<int>::max() - room.w || max_height > std::numeric_limits<int>::max() - room.h)
    return Status::kBadImageSize;
  const Status s = pyramid_.init(model.channel_config(), model.pyramid_config(), max_width + room.w,
                                 max_height + room.h, arena, pyramid_lanes(limits));
  if (s != Status::kOk) return s;
  layout_own(arena);
  if (arena.exhausted()) return Status::kArenaTooSmall;

  nms_ = model_.nms_params();
  // Level-independent parts of the packed trees; offsets follow per level.
  for (int m = 0; m < model_.member_count(); ++m) {
    const CascadeModel& cascade = model_.member(m);
    MemberScan& scan = scans_[m];
    if (scan.packed_depth == 0) continue;
    if (scan.depth2_trees != nullptr) pack_trees(cascade, scan.depth2_trees);
    if (scan.depth3_trees != nullptr) pack_trees(cascade, scan.depth3_trees);
    if (scan.depth4_trees != nullptr) pack_trees(cascade, scan.depth4_trees);
    for (int i = 0; i < scan.offset_slot_count; ++i) scan.offset_slots[i] = OffsetSlot();
  }
  have_pyramid_ = false;
  ready_ = true;
  return Status::kOk;
}

Status Detector::init(const DetectorModel& model, int max_width, int max_height, void* buffer, std::size_t bytes,
                      const DetectorLimits& limits) {
  // Whatever happens below, the previous buffer is no longer ours to use.
  ready_ = false;
  have_pyramid_ = false;
  if (buffer == nullptr) return Status::kNullPointer;
  if (bytes < arena_bytes(model, max_width, max_height, limits)) return Status::kArenaTooSmall;
  Arena arena(buffer, bytes);
  return init(model, max_width, max_height, arena, limits);
}

namespace {

// Largest offset a feature can have must fit the kernels' 32-bit offsets.
bool offsets_fit(const CascadeModel& model, const ConstChannelPlanes& planes) {
  const int channels = model.channel_config().channel_count();
  const std::uint64_t largest = static_cast<std::uint64_t>(channels - 1) * planes.channel_stride +
                                static_cast<std::uint64_t>(model.window_cells_h() - 1) * planes.row_stride +
                                static_cast<std::uint64_t>(model.window_cells_w() - 1);
  return largest <= std::numeric_limits<std::uint32_t>::max();
}

std::uint32_t offset_of(const detector_blob::FeatureRef& f, const ConstChannelPlanes& planes) {
  return static_cast<std::uint32_t>(f.channel * planes.channel_stride +
                                    static_cast<std::size_t>(f.row) * planes.row_stride + f.col);
}

// The split offsets of a complete depth-D member for a level's strides, kSplits per tree.
template <int D>
void compile_split_offsets(const CascadeModel& model, const ConstChannelPlanes& planes, std::uint32_t* offsets) {
  constexpr int kSplits = CascadeTree<D>::kSplits;
  const detector_blob::FeatureRef* features = model.features();
  for (int t = 0; t < model.tree_count(); ++t)
    for (int n = 0; n < kSplits; ++n)
      offsets[static_cast<std::size_t>(kSplits) * t + n] = offset_of(
          features[static_cast<std::size_t>(t) * (2 * kSplits + 1) + n], planes);
}

}  // namespace

const std::uint32_t* Detector::packed_offsets(int member, int level_index, const ConstChannelPlanes& planes) {
  const CascadeModel& cascade = model_.member(member);
  MemberScan& scan = scans_[member];
  const int tree_count = cascade.tree_count();
  const int splits = (1 << scan.packed_depth) - 1;
  const int slot = std::min(level_index, scan.offset_slot_count - 1);
  std::uint32_t* offsets = scan.packed_offsets + static_cast<std::size_t>(slot) * splits * tree_count;
  OffsetSlot& cached = scan.offset_slots[slot];
  if (planes.row_stride == cached.row_stride && planes.channel_stride == cached.channel_stride) return offsets;
  if (!offsets_fit(cascade, planes)) return nullptr;
  if (scan.packed_depth == 2) compile_split_offsets<2>(cascade, planes, offsets);
  if (scan.packed_depth == 3) compile_split_offsets<3>(cascade, planes, offsets);
  if (scan.packed_depth == 4) compile_split_offsets<4>(cascade, planes, offsets);
  cached.row_stride = planes.row_stride;
  cached.channel_stride = planes.channel_stride;
  return offsets;
}

Status Detector::compile_general(int member, const ConstChannelPlanes& planes) {
  const CascadeModel& cascade = model_.member(member);
  MemberScan& scan = scans_[member];
  if (planes.row_stride == scan.compiled_row_stride && planes.channel_stride == scan.compiled_channel_stride)
    return Status::kOk;
  if (!offsets_fit(cascade, planes)) return Status::kFrameTooLarge;
  const std::size_t nodes = static_cast<std::size_t>(cascade.tree_count()) * cascade.nodes_per_tree();
  const detector_blob::FeatureRef* features = cascade.features();
  for (std::size_t i = 0; i < nodes; ++i)
    scan.node_offsets[i] = cascade.children()[i] ? offset_of(features[i], planes) : 0;
  scan.compiled_row_stride = planes.row_stride;
  scan.compiled_channel_stride = planes.channel_stride;
  return Status::kOk;
}

Status Detector::scan_level(int member, int level_index, CascadeHit* hits, Candidate* out, int capacity,
                            int* candidate_count) {
  const CascadeModel& cascade = model_.member(member);
  const detector_blob::DetectorParams& p = cascade.params();
  const PyramidLevel& level = pyramid_.level(level_index);
  const ConstChannelPlanes& planes = level.channels;
  // The member's padded level is the shared one less the padding it does not use, on each side:
  // replicated and zero borders do not depend on their width, so this sub-rectangle holds
  // exactly the cells the member's own pyramid would have.
  const PyramidConfig& shared = model_.pyramid_config();
  const int inset_rows = (shared.pad_h - p.pad_h) / p.shrink;
  const int inset_cols = (shared.pad_w - p.pad_w) / p.shrink;
  const int height = planes.height - 2 * inset_rows;
  const int width = planes.width - 2 * inset_cols;
  const int rows = windows_along(height, p.shrink, p.padded_h, p.stride);
  const int cols = windows_along(width, p.shrink, p.padded_w, p.stride);
  if (rows == 0 || cols == 0) return Status::kOk;
  const int step = p.stride / p.shrink;
  // The pyramid contract promises these; check rather than read out of bounds if it breaks.
  if (planes.data == nullptr || planes.channels < cascade.channel_config().channel_count() || inset_rows < 0 ||
      inset_cols < 0 || (rows - 1) * step + cascade.window_cells_h() > height ||
      (cols - 1) * step + cascade.window_cells_w() > width || planes.row_stride < planes.width ||
      static_cast<std::size_t>(rows) * cols > static_cast<std::size_t>(hit_capacity_))
    return Status::kBadConfig;
  CascadeGrid grid;
  grid.origin = planes.data + static_cast<std::ptrdiff_t>(inset_rows) * planes.row_stride + inset_cols;
  grid.rows = rows;
  grid.cols = cols;
  grid.row_step = static_cast<std::ptrdiff_t>(step) * planes.row_stride;
  grid.col_step = step;
  const CascadeKernels& kernels = cascade_kernels();
  MemberScan& scan = scans_[member];
  int found;
  if (scan.packed_depth != 0) {
    const std::uint32_t* offsets = packed_offsets(member, level_index, planes);
    if (offsets == nullptr) return Status::kFrameTooLarge;
    if (scan.packed_depth == 2) {
      found = kernels.depth2(CascadeDepth2Model{scan.depth2_trees, offsets, p.tree_count}, grid, hits, hit_capacity_);
    } else if (scan.packed_depth == 3) {
      found = kernels.depth3(CascadeDepth3Model{scan.depth3_trees, offsets, p.tree_count}, grid, hits, hit_capacity_);
    } else {
      found = kernels.depth4(CascadeDepth4Model{scan.depth4_trees, offsets, p.tree_count}, grid, hits, hit_capacity_);
    }
  } else {
    if (const Status s = compile_general(member, planes); s != Status::kOk) return s;
    CascadeGeneralModel m;
    m.offsets = scan.node_offsets;
    m.thresholds = cascade.thresholds();
    m.children = cascade.children();
    m.values = cascade.values();
    m.stage_thresholds = cascade.stage_thresholds();
    m.tree_count = p.tree_count;
    m.nodes_per_tree = p.nodes_per_tree;
    found = kernels.general(m, grid, hits, hit_capacity_);
  }

  // Window (r, c) -> box in frame pixels, the toolbox's way: shift = (padded - model)/2 - pad,
  // with the member's own pad (its window grid starts at its own padded origin).
  const double shift_h = (p.padded_h - p.model_h) / 2.0 - p.pad_h;
  const double shift_w = (p.padded_w - p.model_w) / 2.0 - p.pad_w;
  const float box_w = static_cast<float>(p.model_w / static_cast<double>(level.scale));
  const float box_h = static_cast<float>(p.model_h / static_cast<double>(level.scale));
  const bool bundle = model_.is_bundle();
  const MemberMapping& mapping = model_.mapping(member);
  for (int i = 0; i < found; ++i) {
    if (*candidate_count >= capacity) return Status::kOutputTooSmall;
    const CascadeHit& hit = hits[i];
    Candidate& c = out[(*candidate_count)++];
    Box own;
    own.x = static_cast<float>((hit.col * static_cast<double>(p.stride) + shift_w) / level.scale_w);
    own.y = static_cast<float>((hit.row * static_cast<double>(p.stride) + shift_h) / level.scale_h);
    own.w = box_w;
    own.h = box_h;
    c.detection.source = own;
    c.detection.member = member;
    // A plain blob's boxes and scores are the cascade's, untouched.
    c.detection.box = bundle ? mapping.map(own) : own;
    c.detection.score = bundle ? mapping.calibrate(hit.score) : hit.score;
    // The toolbox emits level by level, column-major within a level; bundle members in order
    // (member 0, a plain blob's only one, keeps the toolbox's key).
    c.order = (static_cast<std::uint64_t>(member) << 48) | (static_cast<std::uint64_t>(level_index) << 42) |
              (static_cast<std::uint64_t>(hit.col) << 21) | static_cast<std::uint64_t>(hit.row);
  }
  return Status::kOk;
}

Status Detector::detect(const ImageView& frame, Detections* out, const DetectOptions& options) {
  if (out == nullptr) return Status::kNullPointer;
  out->items = detections_;
  out->count = 0;
  if (!ready_) return Status::kNotInitialised;
  Status s = validate(frame);
  if (s != Status::kOk) return s;
  if (frame.width > max_width_ || frame.height > max_height_) return Status::kFrameTooLarge;

  const double t0 = monotonic_ms();
  have_pyramid_ = false;
  s = pyramid_.compute(frame, pool_);
  last_pyramid_ms_ = monotonic_ms() - t0;
  if (s != Status::kOk) return s;
  have_pyramid_ = true;
  return scan_pyramid(out, options);
}

Status Detector::rescan(Detections* out, const DetectOptions& options) {
  if (out == nullptr) return Status::kNullPointer;
  out->items = detections_;
  out->count = 0;
  if (!ready_ || !have_pyramid_) return Status::kNotInitialised;
  return scan_pyramid(out, options);
}

Status Detector::scan_pyramid(Detections* out, const DetectOptions& options) {
  const double t0 = monotonic_ms();
  int candidates = 0;
  if (pool_.parallel_for != nullptr && lane_count_ > 1 && scans_can_split()) {
    if (const Status s = scan_in_lanes(&candidates); s != Status::kOk) return s;
  } else {
    for (int m = 0; m < model_.member_count(); ++m)
      for (int i = 0; i < pyramid_.level_count(); ++i)
        if (const Status s = scan_level(m, i, lanes_[0].hits, candidates_, limits_.max_candidates, &candidates);
            s != Status::kOk)
          return s;
  }
  NmsParams nms = nms_;
  if (!options.nms) nms.type = detector_blob::NmsType::kNone;
  // Without NMS every member's raw windows are the output, whatever the fusion.
  if (options.nms && model_.fusion() == bundle_blob::Fusion::kAgreement) {
    candidates = fuse_by_agreement(candidates_, candidates, &model_.member_nms_params(0), model_.member_count(),
                                   model_.agreement(), suppressed_);
    nms.across_members_only = true;
  }
  const int kept = non_max_suppression(candidates_, candidates, nms, suppressed_);
  for (int i = 0; i < kept; ++i) detections_[i] = candidates_[i].detection;
  out->count = kept;
  last_cascade_ms_ = monotonic_ms() - t0;
  return Status::kOk;
}

// Scans write their member's offset table for their level: lanes may share them out when every
// (member, level) has a table of its own (packed trees, a slot per level).
bool Detector::scans_can_split() const {
  for (int m = 0; m < model_.member_count(); ++m)
    if (scans_[m].packed_depth == 0 || pyramid_.level_count() > scans_[m].offset_slot_count) return false;
  return true;
}

Status Detector::scan_in_lanes(int* candidate_count) {
  struct Round {
    Detector* detector;
    int levels;
    int scans;
    std::atomic<int> next_scan{0};
    Status status[DetectorLimits::kMaxWorkers];
  };
  Round round;
  round.detector = this;
  round.levels = pyramid_.level_count();
  round.scans = model_.member_count() * round.levels;
  for (int l = 0; l < lane_count_; ++l) round.status[l] = Status::kOk;
  run_tasks(
      pool_, lane_count_,
      [](void* context, int lane) {
        Round& r = *static_cast<Round*>(context);
        Detector& d = *r.detector;
        ScanLane& own = d.lanes_[lane];
        int filled = 0;
        // Scans are taken in the one-thread order, the largest levels of each member first.
        for (int k = r.next_scan.fetch_add(1); k < r.scans; k = r.next_scan.fetch_add(1)) {
          ScanResult& result = d.scan_results_[k];
          result.lane = lane;
          result.begin = filled;
          const Status s = d.scan_level(k / r.levels, k % r.levels, own.hits, own.candidates, d.limits_.max_candidates,
                                        &filled);
          result.count = filled - result.begin;
          if (s != Status::kOk) {
            r.status[lane] = s;
            return;
          }
        }
      },
      &round);
  for (int l = 0; l < lane_count_; ++l)
    if (round.status[l] != Status::kOk) return round.status[l];
  // A lane's list overflows only when the frame's does: the merged count decides, as on one thread.
  int total = 0;
  for (int k = 0; k < round.scans; ++k) {
    const ScanResult& result = scan_results_[k];
    if (result.count > limits_.max_candidates - total) return Status::kOutputTooSmall;
    std::memcpy(candidates_ + total, lanes_[result.lane].candidates + result.begin,
                sizeof(Candidate) * static_cast<std::size_t>(result.count));
    total += result.count;
  }
  *candidate_count = total;
  return Status::kOk;
}

Status Detector::detect(const ImageView& frame, Detection* out, int capacity, int* count,
                        const DetectOptions& options) {
  if (out == nullptr || count == nullptr) return Status::kNullPointer;
  *count = 0;
  Detections found;
  const Status s = detect(frame, &found, options);
  if (s != Status::kOk) return s;
  *count = found.count;
  if (found.count > capacity) return Status::kOutputTooSmall;
  std::memcpy(out, found.items, sizeof(Detection) * static_cast<std::size_t>(found.count));
  return Status::kOk;
}

}  // namespace ubd
