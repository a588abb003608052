// The C interface over the engine's public API (DetectorModel, Detector, PoseModel,
// PoseClassifier). Every entry point catches everything: no exception crosses into C.
#include "engine/capi/ubd.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>

#include "engine/blob/blob_format.h"
#include "engine/core/status.h"
#include "engine/core/upper_body.h"
#include "engine/detect/detector.h"
#include "engine/pose/pose_classifier.h"
#include "platform/arena.h"
#include "platform/clock.h"
#include "platform/file_map.h"
#include "simd/isa.h"

static_assert(UBD_OK == static_cast<int>(ubd::Status::kOk), "status values");
static_assert(UBD_NULL_POINTER == static_cast<int>(ubd::Status::kNullPointer), "status values");
static_assert(UBD_BAD_IMAGE_SIZE == static_cast<int>(ubd::Status::kBadImageSize), "status values");
static_assert(UBD_BAD_STRIDE == static_cast<int>(ubd::Status::kBadStride), "status values");
static_assert(UBD_BAD_PIXEL_FORMAT == static_cast<int>(ubd::Status::kBadPixelFormat), "status values");
static_assert(UBD_FRAME_TOO_LARGE == static_cast<int>(ubd::Status::kFrameTooLarge), "status values");
static_assert(UBD_FRAME_TOO_SMALL == static_cast<int>(ubd::Status::kFrameTooSmall), "status values");
static_assert(UBD_ARENA_TOO_SMALL == static_cast<int>(ubd::Status::kArenaTooSmall), "status values");
static_assert(UBD_NOT_INITIALISED == static_cast<int>(ubd::Status::kNotInitialised), "status values");
static_assert(UBD_BAD_CONFIG == static_cast<int>(ubd::Status::kBadConfig), "status values");
static_assert(UBD_BAD_MODEL == static_cast<int>(ubd::Status::kBadModel), "status values");
static_assert(UBD_BAD_BOX == static_cast<int>(ubd::Status::kBadBox), "status values");
static_assert(UBD_OUTPUT_TOO_SMALL == static_cast<int>(ubd::Status::kOutputTooSmall), "status values");
static_assert(UBD_INTERNAL_ERROR == static_cast<int>(ubd::Status::kInternalError), "status values");
static_assert(UBD_PIXEL_RGB8 == static_cast<int>(ubd::PixelFormat::kRgb8) &&
                  UBD_PIXEL_BGR8 == static_cast<int>(ubd::PixelFormat::kBgr8) &&
                  UBD_PIXEL_RGBA8 == static_cast<int>(ubd::PixelFormat::kRgba8) &&
                  UBD_PIXEL_BGRA8 == static_cast<int>(ubd::PixelFormat::kBgra8) &&
                  UBD_PIXEL_GRAY8 == static_cast<int>(ubd::PixelFormat::kGray8),
              "pixel formats");
static_assert(UBD_POSE_CLASS_COUNT == ubd::kPoseClassCount, "pose classes");

struct ubd_model {
  int kind = 0;
  ubd::MappedFile file;  // empty for ubd_model_open_memory
  ubd::DetectorModel detector;
  ubd::PoseModel pose;
};

struct ubd_detector {
  ubd::Detector detector;
  ubd::PoseClassifier pose;
  bool has_pose = false;
  void* owned = nullptr;  // the malloc'ed arena of ubd_detector_create
  int max_detections = 0;
  double detect_ms = 0;
  double pose_ms = 0;
  ubd_parallel_for_fn parallel_for = nullptr;  // the caller's pool (ubd_detector_set_parallel_for)
  void* pool_context = nullptr;
};

namespace {

ubd_status to_c(ubd::Status s) { return static_cast<ubd_status>(static_cast<int>(s)); }

void write_message(char* message, std::size_t bytes, const char* text) {
  if (message == nullptr || bytes == 0) return;
  std::snprintf(message, bytes, "%s", text);
}

ubd_status open_model(ubd_model* m, const void* data, std::size_t size, char* message, std::size_t message_bytes) {
  if (data == nullptr) {
    write_message(message, message_bytes, "model: null data");
    return UBD_NULL_POINTER;
  }
  std::uint32_t kind = 0;
  if (size >= sizeof(ubd::blob::BlobHeader))
    std::memcpy(&kind, static_cast<const std::uint8_t*>(data) + offsetof(ubd::blob::BlobHeader, model_kind),
                sizeof kind);
  ubd::Status s;
  if (kind == ubd::blob::kKindPoseClassifier) {
    s = m->pose.open(data, size);
    if (s == ubd::Status::kOk) m->kind = UBD_MODEL_POSE;
    else write_message(message, message_bytes, m->pose.error());
  } else {
    // Detector blobs, and anything unrecognisable: the detector's reader says what is wrong.
    s = m->detector.open(data, size);
    if (s == ubd::Status::kOk) m->kind = UBD_MODEL_DETECTOR;
    else write_message(message, message_bytes, m->detector.error());
  }
  return to_c(s);
}

// Opens the blob into a freshly allocated `m` and gives it to the caller through `out`; on
// failure `m` is deleted and `out` stays null.
ubd_status hand_over_opened(ubd_model* m, const void* data, std::size_t size, ubd_model** out, char* message,
                            std::size_t message_bytes) {
  const ubd_status s = open_model(m, data, size, message, message_bytes);
  if (s != UBD_OK) {
    delete m;
    return s;
  }
  *out = m;
  return UBD_OK;
}

constexpr std::size_t kAlign = ubd::Arena::kAlign;
constexpr std::size_t kHandleBytes = (sizeof(ubd_detector) + kAlign - 1) / kAlign * kAlign;
static_assert(alignof(ubd_detector) <= kAlign, "handle alignment");

bool detector_model(const ubd_model* m) { return m != nullptr && m->kind == UBD_MODEL_DETECTOR; }
bool pose_model_ok(const ubd_model* m) { return m == nullptr || m->kind == UBD_MODEL_POSE; }

// Layout of a detector buffer: slack to align, the handle, the Detector's arena, the pose
// classifier's arena (each engine part aligns inside its own share).
struct Layout {
  std::size_t detector = 0;
  std::size_t pose = 0;
  std::size_t total = 0;
};

ubd::DetectorLimits limits_for(int max_workers) {
  ubd::DetectorLimits limits;
  limits.max_workers = max_workers;
  return limits;
}

bool layout(const ubd_model* model, const ubd_model* pose_model, int w, int h, int max_workers, Layout* out) {
  if (!detector_model(model) || !pose_model_ok(pose_model)) return false;
  out->detector = ubd::Detector::arena_bytes(model->detector, w, h, limits_for(max_workers));
  if (out->detector == 0) return false;
  out->pose = 0;
  if (pose_model != nullptr) {
    out->pose = ubd::PoseClassifier::arena_bytes(pose_model->pose);
    if (out->pose == 0) return false;
  }
  std::size_t t = ubd::Arena::add(kAlign - 1, kHandleBytes);
  t = ubd::Arena::add(t, out->detector);
  t = ubd::Arena::add(t, out->pose);
  if (t == ubd::Arena::kImpossible) return false;
  out->total = t;
  return true;
}

ubd_status init_detector(const ubd_model* model, const ubd_model* pose_model, int max_width, int max_height,
                         int max_workers, void* arena, std::size_t arena_bytes, ubd_detector** out) {
  if (out == nullptr) return UBD_NULL_POINTER;
  *out = nullptr;
  if (model == nullptr || arena == nullptr) return UBD_NULL_POINTER;
  if (!detector_model(model) || !pose_model_ok(pose_model)) return UBD_BAD_ARGUMENT;
  if (max_width <= 0 || max_height <= 0) return UBD_BAD_IMAGE_SIZE;
  Layout l;
  if (!layout(model, pose_model, max_width, max_height, max_workers, &l)) return UBD_BAD_CONFIG;
  if (arena_bytes < l.total) return UBD_ARENA_TOO_SMALL;
  auto base = reinterpret_cast<std::uintptr_t>(arena);
  auto* p = reinterpret_cast<std::uint8_t*>((base + kAlign - 1) / kAlign * kAlign);
  auto* d = new (p) ubd_detector();
  p += kHandleBytes;
  ubd::Status s = d->detector.init(model->detector, max_width, max_height, p, l.detector, limits_for(max_workers));
  p += l.detector;
  if (s == ubd::Status::kOk && pose_model != nullptr) {
    ubd::Arena pose_arena(p, l.pose);
    s = d->pose.init(pose_model->pose, pose_arena);
    d->has_pose = s == ubd::Status::kOk;
  }
  if (s != ubd::Status::kOk) {
    d->~ubd_detector();
    return to_c(s);
  }
  d->max_detections = ubd::DetectorLimits().max_candidates;
  *out = d;
  return UBD_OK;
}

// The engine's hook over the caller's C function pointer (the same shape: worker_pool.h).
void call_parallel_for(void* detector, int task_count, ubd::WorkerTask task, void* task_context) {
  const ubd_detector* d = static_cast<const ubd_detector*>(detector);
  d->parallel_for(d->pool_context, task_count, task, task_context);
}

void fill_pose(ubd_detector* d, const ubd::ImageView& frame, ubd_detection* r) {
  r->pose = UBD_POSE_NONE;
  std::fill(r->pose_scores, r->pose_scores + UBD_POSE_CLASS_COUNT, 0.0f);
  if (!d->has_pose) return;
  const ubd::Box ub{r->upper_body.x, r->upper_body.y, r->upper_body.w, r->upper_body.h};
  ubd::PoseResult pr;
  if (d->pose.classify(frame, ub, &pr) != ubd::Status::kOk) return;
  r->pose = static_cast<int>(pr.label);
  std::copy(pr.scores, pr.scores + UBD_POSE_CLASS_COUNT, r->pose_scores);
}

}  // namespace

extern "C" {

const char* ubd_status_message(ubd_status status_value) {
  // As an integer: C callers may pass any int.
  std::underlying_type_t<ubd_status> status;
  std::memcpy(&status, &status_value, sizeof status);
  switch (status) {
    case UBD_FILE_ERROR: return "model file cannot be opened or mapped";
    case UBD_OUT_OF_MEMORY: return "out of memory";
    case UBD_BAD_ARGUMENT: return "bad argument (unknown or unavailable ISA, or a model of the wrong kind)";
    default: break;
  }
  if (status < UBD_OK || status > UBD_INTERNAL_ERROR) return "unknown status";
  return ubd::status_message(static_cast<ubd::Status>(static_cast<int>(status)));
}

const char* ubd_version(void) { return "0.1.0"; }

ubd_status ubd_set_isa(const char* name) {
  try {
    if (name == nullptr) return UBD_NULL_POINTER;
    ubd::Isa isa;
    if (!ubd::parse_isa(name, &isa) || !ubd::force_isa(isa)) return UBD_BAD_ARGUMENT;
    return UBD_OK;
  } catch (...) {
    return UBD_INTERNAL_ERROR;
  }
}

const char* ubd_active_isa(void) {
  try {
    return ubd::isa_name(ubd::active_isa());
  } catch (...) {
    return "?";
  }
}

ubd_status ubd_model_open_file(const char* path, ubd_model** out, char* message, size_t message_bytes) {
  try {
    write_message(message, message_bytes, "");
    if (out == nullptr) return UBD_NULL_POINTER;
    *out = nullptr;
    if (path == nullptr) return UBD_NULL_POINTER;
    auto* m = new (std::nothrow) ubd_model();
    if (m == nullptr) return UBD_OUT_OF_MEMORY;
    if (!m->file.open(path)) {
      write_message(message, message_bytes, m->file.error().c_str());
      delete m;
      return UBD_FILE_ERROR;
    }
    return hand_over_opened(m, m->file.data(), m->file.size(), out, message, message_bytes);
  } catch (...) {
    return UBD_INTERNAL_ERROR;
  }
}

ubd_status ubd_model_open_memory(const void* data, size_t size, ubd_model** out, char* message, size_t message_bytes) {
  try {
    write_message(message, message_bytes, "");
    if (out == nullptr) return UBD_NULL_POINTER;
    *out = nullptr;
    auto* m = new (std::nothrow) ubd_model();
    if (m == nullptr) return UBD_OUT_OF_MEMORY;
    return hand_over_opened(m, data, size, out, message, message_bytes);
  } catch (...) {
    return UBD_INTERNAL_ERROR;
  }
}

int ubd_model_kind_of(const ubd_model* model) { return model == nullptr ? 0 : model->kind; }

void ubd_model_close(ubd_model* model) { delete model; }

size_t ubd_detector_arena_bytes_workers(const ubd_model* model, const ubd_model* pose_model, int max_width,
                                        int max_height, int max_workers) {
  try {
    Layout l;
    return layout(model, pose_model, max_width, max_height, max_workers, &l) ? l.total : 0;
  } catch (...) {
    return 0;
  }
}

size_t ubd_detector_arena_bytes(const ubd_model* model, const ubd_model* pose_model, int max_width, int max_height) {
  return ubd_detector_arena_bytes_workers(model, pose_model, max_width, max_height, 1);
}

ubd_status ubd_detector_init_workers(const ubd_model* model, const ubd_model* pose_model, int max_width, int max_height,
                                     int max_workers, void* arena, size_t arena_bytes, ubd_detector** out) {
  try {
    return init_detector(model, pose_model, max_width, max_height, max_workers, arena, arena_bytes, out);
  } catch (...) {
    return UBD_INTERNAL_ERROR;
  }
}

ubd_status ubd_detector_init(const ubd_model* model, const ubd_model* pose_model, int max_width, int max_height,
                             void* arena, size_t arena_bytes, ubd_detector** out) {
  return ubd_detector_init_workers(model, pose_model, max_width, max_height, 1, arena, arena_bytes, out);
}

ubd_status ubd_detector_create_workers(const ubd_model* model, const ubd_model* pose_model, int max_width,
                                       int max_height, int max_workers, ubd_detector** out) {
  try {
    if (out == nullptr) return UBD_NULL_POINTER;
    *out = nullptr;
    if (model == nullptr) return UBD_NULL_POINTER;
    if (!detector_model(model) || !pose_model_ok(pose_model)) return UBD_BAD_ARGUMENT;
    if (max_width <= 0 || max_height <= 0) return UBD_BAD_IMAGE_SIZE;
    const std::size_t bytes = ubd_detector_arena_bytes_workers(model, pose_model, max_width, max_height, max_workers);
    if (bytes == 0) return UBD_BAD_CONFIG;
    void* arena = std::malloc(bytes);
    if (arena == nullptr) return UBD_OUT_OF_MEMORY;
    const ubd_status s = init_detector(model, pose_model, max_width, max_height, max_workers, arena, bytes, out);
    if (s != UBD_OK) {
      std::free(arena);
      return s;
    }
    (*out)->owned = arena;
    return UBD_OK;
  } catch (...) {
    return UBD_INTERNAL_ERROR;
  }
}

ubd_status ubd_detector_create(const ubd_model* model, const ubd_model* pose_model, int max_width, int max_height,
                               ubd_detector** out) {
  return ubd_detector_create_workers(model, pose_model, max_width, max_height, 1, out);
}

ubd_status ubd_detector_set_parallel_for(ubd_detector* detector, ubd_parallel_for_fn parallel_for, void* pool_context) {
  if (detector == nullptr) return UBD_NULL_POINTER;
  detector->parallel_for = parallel_for;
  detector->pool_context = pool_context;
  detector->detector.set_worker_pool(parallel_for == nullptr ? ubd::WorkerPool()
                                                             : ubd::WorkerPool{&call_parallel_for, detector});
  return UBD_OK;
}

void ubd_detector_destroy(ubd_detector* detector) {
  if (detector == nullptr) return;
  void* owned = detector->owned;
  detector->~ubd_detector();
  std::free(owned);
}

int ubd_detector_max_detections(const ubd_detector* detector) {
  return detector == nullptr ? 0 : detector->max_detections;
}

ubd_status ubd_detect(ubd_detector* detector, const ubd_image* frame, ubd_detection* out, int capacity, int* count) {
  try {
    if (count != nullptr) *count = 0;
    if (detector == nullptr || frame == nullptr || count == nullptr) return UBD_NULL_POINTER;
    if (capacity < 0) return UBD_BAD_CONFIG;
    if (out == nullptr && capacity > 0) return UBD_NULL_POINTER;
    // Read as an integer: C callers may store any int in the enum field.
    std::underlying_type_t<ubd_pixel_format> format;
    std::memcpy(&format, &frame->format, sizeof format);
    if (format < UBD_PIXEL_RGB8 || format > UBD_PIXEL_GRAY8) return UBD_BAD_PIXEL_FORMAT;
    const ubd::ImageView view{frame->data, frame->width, frame->height, frame->stride,
                              static_cast<ubd::PixelFormat>(format)};
    const double t0 = ubd::monotonic_ms();
    ubd::Detections found;
    const ubd::Status s = detector->detector.detect(view, &found);
    const double t1 = ubd::monotonic_ms();
    detector->detect_ms = t1 - t0;
    detector->pose_ms = 0;
    if (s != ubd::Status::kOk) return to_c(s);
    const int n = std::min(found.count, capacity);
    for (int i = 0; i < n; ++i) {
      const ubd::Detection& d = found.items[i];
      ubd_detection& r = out[i];
      r.box = ubd_box{d.box.x, d.box.y, d.box.w, d.box.h};
      r.score = d.score;
      const ubd::Box ub = ubd::pose_square(d.box);
      r.upper_body = ubd_box{ub.x, ub.y, ub.w, ub.h};
      fill_pose(detector, view, &r);
    }
    detector->pose_ms = ubd::monotonic_ms() - t1;
    *count = found.count;
    return found.count > capacity ? UBD_OUTPUT_TOO_SMALL : UBD_OK;
  } catch (...) {
    return UBD_INTERNAL_ERROR;
  }
}

double ubd_detector_last_detect_ms(const ubd_detector* detector) {
  return detector == nullptr ? 0 : detector->detect_ms;
}

double ubd_detector_last_pose_ms(const ubd_detector* detector) { return detector == nullptr ? 0 : detector->pose_ms; }

const char* ubd_pose_name(int pose) { return ubd::pose_class_name(pose); }

}  // extern "C"
