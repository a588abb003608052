/* ubd.h: the C interface of the ubd upper-body detection engine (C99 declarations,
 * tested from C11). Link: libubd (CMake target ubd::capi, pkg-config `ubd`).
 *
 * USAGE
 *   ubd_model* det_model = NULL;  ubd_model* pose_model = NULL;
 *   char why[256];
 *   if (ubd_model_open_file("acfinria.ubm", &det_model, why, sizeof why) != UBD_OK) puts(why);
 *   ubd_model_open_file("pose.ubm", &pose_model, why, sizeof why);       (optional)
 *
 *   size_t bytes = ubd_detector_arena_bytes(det_model, pose_model, 640, 480);
 *   void* arena = my_buffer;     (caller memory of at least `bytes`, any alignment) ...
 *   ubd_detector* det = NULL;
 *   ubd_detector_init(det_model, pose_model, 640, 480, arena, bytes, &det);
 *   ... or let the library allocate it once:  ubd_detector_create(det_model, pose_model, 640, 480, &det);
 *
 *   ubd_image frame = {pixels, 640, 480, 640 * 3, UBD_PIXEL_RGB8};
 *   ubd_detection found[64];  int count = 0;
 *   ubd_status s = ubd_detect(det, &frame, found, 64, &count);        (no heap allocation)
 *   if (s != UBD_OK) puts(ubd_status_message(s));
 *   for (int i = 0; i < count && i < 64; ++i) printf("%s\n", ubd_pose_name(found[i].pose));
 *
 *   ubd_detector_destroy(det);  ubd_model_close(pose_model);  ubd_model_close(det_model);
 *
 * MEMORY
 *   - ubd_model_open_* allocate the model handle once (the engine's view of the blob, no copy of
 *     the blob) and, for files, map the file read-only;
 *     ubd_model_open_memory uses the caller's bytes in place (they must outlive the model).
 *   - A detector lives entirely in one buffer: ubd_detector_arena_bytes() gives its exact size
 *     (handle, channel pyramid, candidate lists, pose classifier), ubd_detector_init() builds it
 *     inside a caller buffer of that size (any alignment), ubd_detector_create() allocates that
 *     buffer once with malloc. Nothing allocates after that: ubd_detect() never touches the heap.
 *
 * ERRORS
 *   Every call that can fail returns a ubd_status; ubd_status_message() describes it. Calls that
 *   read a model also write the detailed reason (e.g. which blob section is wrong) into an optional
 *   caller buffer. No C++ exception ever leaves the library; no call aborts on bad input.
 *
 * THREADS
 *   - Models are read-only after open: any number of threads and detectors may share one.
 *   - A detector holds mutable working memory: one thread at a time per detector. To detect on
 *     several threads, give each thread its own detector (they may share the models).
 *   - One ubd_detect() may also use the caller's worker pool (the library never starts a thread):
 *     size the detector for its concurrency (ubd_detector_arena_bytes_workers() and
 *     ubd_detector_init_workers() / ubd_detector_create_workers() with max_workers), then give it
 *     the pool's parallel_for (ubd_detector_set_parallel_for()). Detections are identical, in the
 *     same order, with or without the pool.
 *   - ubd_set_isa() changes a process-wide setting: call it at start-up, never while another
 *     thread is inside ubd_detect(). Every other function is reentrant.
 *
 * BOXES
 *   0-based continuous pixel coordinates, (x, y) the top-left corner. `box` is the detector's
 *   window (a pedestrian-shaped box for full-body models); `upper_body` is the square the pose
 *   classifier looks at (the top w x w of boxes taller than 1.5 w, else the box itself).
 *   Detections are sorted by score, highest first.
 */
#ifndef UBD_CAPI_UBD_H
#define UBD_CAPI_UBD_H

#include <stddef.h>
#include <stdint.h>

#if defined(__GNUC__)
#define UBD_API __attribute__((visibility("default")))
#else
#define UBD_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define UBD_VERSION_MAJOR 0
#define UBD_VERSION_MINOR 1
#define UBD_VERSION_PATCH 0

/* The engine's status codes (same values as ubd::Status), then the C interface's own. */
typedef enum ubd_status {
  UBD_OK = 0,
  UBD_NULL_POINTER = 1,      /* a required pointer is null */
  UBD_BAD_IMAGE_SIZE = 2,    /* width or height <= 0 */
  UBD_BAD_STRIDE = 3,        /* row stride smaller than a row of pixels */
  UBD_BAD_PIXEL_FORMAT = 4,  /* pixel format not accepted */
  UBD_FRAME_TOO_LARGE = 5,   /* frame larger than the detector's maximum */
  UBD_FRAME_TOO_SMALL = 6,   /* frame smaller than the model window */
  UBD_ARENA_TOO_SMALL = 7,   /* buffer smaller than ubd_detector_arena_bytes() */
  UBD_NOT_INITIALISED = 8,   /* handle not (successfully) initialised */
  UBD_BAD_CONFIG = 9,        /* inconsistent sizes or options (e.g. a maximum frame too large) */
  UBD_BAD_MODEL = 10,        /* model blob rejected (the message buffer says why) */
  UBD_BAD_BOX = 11,          /* box outside the frame or too small to classify */
  UBD_OUTPUT_TOO_SMALL = 12, /* more detections than the caller's array holds (it is filled) */
  UBD_INTERNAL_ERROR = 13,   /* a bug in ubd */
  UBD_FILE_ERROR = 100,      /* model file cannot be opened or mapped */
  UBD_OUT_OF_MEMORY = 101,   /* malloc failed in an _open or _create call */
  UBD_BAD_ARGUMENT = 102,    /* unknown ISA name, model of the wrong kind for this argument */
} ubd_status;

/* A static, never-null English description of `status`. */
UBD_API const char* ubd_status_message(ubd_status status);
/* "0.1.0" */
UBD_API const char* ubd_version(void);

/* ---- Instruction set ---- */
/* Forces the kernels' ISA: "scalar", "sse41", "avx2", "avx512", "neon". UBD_BAD_ARGUMENT (and
 * nothing changes) when unknown or not available on this CPU. Process-wide; see THREADS. */
UBD_API ubd_status ubd_set_isa(const char* name);
/* Name of the ISA in use (the best available one unless forced). */
UBD_API const char* ubd_active_isa(void);

/* ---- Models ---- */
typedef struct ubd_model ubd_model;

typedef enum ubd_model_kind {
  UBD_MODEL_DETECTOR = 1, /* ACF soft cascade (acfinria.ubm, ubd_upperbody_*.ubm) */
  UBD_MODEL_POSE = 2,     /* orientation classifier (pose.ubm) */
} ubd_model_kind;

/* Maps and checks a model blob (either kind). On failure *out is NULL and, when `message` is
 * not NULL, the reason is written there (truncated to message_bytes, always terminated). */
UBD_API ubd_status ubd_model_open_file(const char* path, ubd_model** out, char* message, size_t message_bytes);
/* Same over caller bytes (e.g. a blob linked into firmware by `ubd blob-to-c`), used in place:
 * they must stay valid and unchanged until ubd_model_close(). 8-byte alignment is required. */
UBD_API ubd_status ubd_model_open_memory(const void* data, size_t size, ubd_model** out, char* message,
                                         size_t message_bytes);
/* Kind of an open model; 0 for NULL. */
UBD_API int ubd_model_kind_of(const ubd_model* model);
/* Frees the handle (and unmaps the file). NULL is allowed. Detectors using it must be gone. */
UBD_API void ubd_model_close(ubd_model* model);

/* ---- Detector ---- */
typedef struct ubd_detector ubd_detector;

typedef enum ubd_pixel_format {
  UBD_PIXEL_RGB8 = 0,
  UBD_PIXEL_BGR8 = 1,
  UBD_PIXEL_RGBA8 = 2,
  UBD_PIXEL_BGRA8 = 3,
  UBD_PIXEL_GRAY8 = 4,
} ubd_pixel_format;

/* A non-owning view of an 8-bit frame; rows `stride` bytes apart (>= width * bytes per pixel). */
typedef struct ubd_image {
  const uint8_t* data;
  int width;
  int height;
  ptrdiff_t stride;
  ubd_pixel_format format;
} ubd_image;

typedef struct ubd_box {
  float x, y, w, h;
} ubd_box;

#define UBD_POSE_CLASS_COUNT 8
/* Orientations (seen by the camera): index order goes round the compass. */
typedef enum ubd_pose {
  UBD_POSE_NONE = -1, /* no pose model, or the upper body is not inside the frame */
  UBD_POSE_N = 0,     /* back to the camera */
  UBD_POSE_NE = 1,
  UBD_POSE_E = 2, /* profile facing image-right */
  UBD_POSE_SE = 3,
  UBD_POSE_S = 4, /* chest to the camera */
  UBD_POSE_SW = 5,
  UBD_POSE_W = 6,
  UBD_POSE_NW = 7,
} ubd_pose;

typedef struct ubd_detection {
  ubd_box box;                             /* the detector's window */
  float score;                             /* cascade score (higher = more confident) */
  ubd_box upper_body;                      /* the square the pose is classified on */
  int pose;                                /* ubd_pose */
  float pose_scores[UBD_POSE_CLASS_COUNT]; /* class scores (higher = better); 0 when pose is NONE */
} ubd_detection;

/* Exact bytes of a detector for frames up to max_width x max_height (any alignment of the buffer
 * included); `pose_model` may be NULL (no orientation). 0 when a model is NULL or of the wrong
 * kind, or the size is impossible. */
UBD_API size_t ubd_detector_arena_bytes(const ubd_model* model, const ubd_model* pose_model, int max_width,
                                        int max_height);
/* Builds a detector inside `arena` (at least ubd_detector_arena_bytes() bytes, caller-owned, must
 * outlive the detector; ubd_detector_destroy() does not free it). *out points into the arena. */
UBD_API ubd_status ubd_detector_init(const ubd_model* model, const ubd_model* pose_model, int max_width, int max_height,
                                     void* arena, size_t arena_bytes, ubd_detector** out);
/* Same with the arena allocated (once) by the library and freed by ubd_detector_destroy(). */
UBD_API ubd_status ubd_detector_create(const ubd_model* model, const ubd_model* pose_model, int max_width,
                                       int max_height, ubd_detector** out);
/* Ends the detector (frees its arena if ubd_detector_create() allocated it). NULL is allowed. */
UBD_API void ubd_detector_destroy(ubd_detector* detector);

/* ---- Worker pool (optional) ----
 * parallel_for(pool_context, task_count, task, task_context) must call task(task_context, i)
 * once for every i in [0, task_count), on any threads, in any order, any number at once (one
 * thread calling them in turn is valid), and return when all have returned. ubd_detect() calls
 * it from its own thread, several times per frame, with task_count <= max_workers; task i owns
 * its own scratch in the detector's arena, and tasks never wait for each other. */
typedef void (*ubd_task_fn)(void* task_context, int index);
typedef void (*ubd_parallel_for_fn)(void* pool_context, int task_count, ubd_task_fn task, void* task_context);

/* The ubd_detector_arena_bytes / _init / _create of a detector that hands its work to a pool of
 * up to max_workers threads (1..64; 1 = the plain functions). Each worker beyond the first adds
 * its own scratch (at 640x480: +5.4 MB for the second, +0.65 MB for each further one).
 * 0 / UBD_BAD_CONFIG for max_workers outside 1..64. */
UBD_API size_t ubd_detector_arena_bytes_workers(const ubd_model* model, const ubd_model* pose_model, int max_width,
                                                int max_height, int max_workers);
UBD_API ubd_status ubd_detector_init_workers(const ubd_model* model, const ubd_model* pose_model, int max_width,
                                             int max_height, int max_workers, void* arena, size_t arena_bytes,
                                             ubd_detector** out);
UBD_API ubd_status ubd_detector_create_workers(const ubd_model* model, const ubd_model* pose_model, int max_width,
                                               int max_height, int max_workers, ubd_detector** out);
/* The pool the next ubd_detect() calls use; parallel_for NULL: the calling thread alone (the
 * default). Orientation (pose) is classified on the calling thread. */
UBD_API ubd_status ubd_detector_set_parallel_for(ubd_detector* detector, ubd_parallel_for_fn parallel_for,
                                                 void* pool_context);

/* The most detections one frame can produce (the candidate limit): an array this long never
 * gets UBD_OUTPUT_TOO_SMALL. */
UBD_API int ubd_detector_max_detections(const ubd_detector* detector);

/* Detects upper bodies on `frame` (any size up to the detector's maximum) and classifies each
 * one's orientation when the detector has a pose model. Writes min(found, capacity) detections
 * (best first) to `out` and the number found to *count; UBD_OUTPUT_TOO_SMALL when found >
 * capacity (the array then holds the best `capacity`). Never allocates. On any other error
 * *count is 0. */
UBD_API ubd_status ubd_detect(ubd_detector* detector, const ubd_image* frame, ubd_detection* out, int capacity,
                              int* count);

/* Milliseconds the last ubd_detect() spent in detection (pyramid + cascade + NMS) and in pose. */
UBD_API double ubd_detector_last_detect_ms(const ubd_detector* detector);
UBD_API double ubd_detector_last_pose_ms(const ubd_detector* detector);

/* "N", "NE", ... "NW"; "?" for UBD_POSE_NONE or anything else. */
UBD_API const char* ubd_pose_name(int pose);

#ifdef __cplusplus
}
#endif

#endif /* UBD_CAPI_UBD_H */
