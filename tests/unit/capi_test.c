/* The C API (engine/capi/ubd.h) from C11: real detections of the shipped AcfInria model against
 * the toolbox's on test640x480, orientations on the Penn-Fudan sample, caller and library
 * arenas, zero heap allocations in ubd_detect(), and every bad input answered by a status; a
 * function-pointer worker pool gives the detections of a detector without one. */
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/capi/ubd.h"
#include "tests/support/alloc_counter_c.h"

static int g_failures = 0;
#define CHECK(cond)                                                            \
  do {                                                                         \
    if (!(cond)) {                                                             \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++g_failures;                                                            \
    }                                                                          \
  } while (0)
#define CHECK_STATUS(expr, want)                                                                 \
  do {                                                                                           \
    ubd_status got_ = (expr);                                                                    \
    if (got_ != (want)) {                                                                        \
      fprintf(stderr, "%s:%d: %s gave %d (%s), want %d\n", __FILE__, __LINE__, #expr, (int)got_, \
              ubd_status_message(got_), (int)(want));                                            \
      ++g_failures;                                                                              \
    }                                                                                            \
  } while (0)

typedef struct {
  int width, height;
  uint8_t* pixels; /* RGB, rows width * 3 bytes */
} image;

static char* path_of(const char* relative) {
  static char buf[4096];
  snprintf(buf, sizeof buf, "%s/%s", UBD_TEST_DATA_DIR, relative);
  return buf;
}

static int read_ppm(const char* path, image* out) {
  FILE* f = fopen(path, "rb");
  if (f == NULL) return 0;
  int maxval = 0;
  if (fscanf(f, "P6 %d %d %d", &out->width, &out->height, &maxval) != 3 || maxval != 255) {
    fclose(f);
    return 0;
  }
  fgetc(f);
  const size_t n = (size_t)out->width * out->height * 3;
  out->pixels = malloc(n);
  const int ok = out->pixels != NULL && fread(out->pixels, 1, n, f) == n;
  fclose(f);
  return ok;
}

static uint8_t* read_file(const char* path, size_t* size) {
  FILE* f = fopen(path, "rb");
  if (f == NULL) return NULL;
  fseek(f, 0, SEEK_END);
  *size = (size_t)ftell(f);
  fseek(f, 0, SEEK_SET);
  /* 8-byte aligned, as the blob reader requires. */
  uint8_t* p = aligned_alloc(64, (*size + 63) / 64 * 64);
  if (p != NULL && fread(p, 1, *size, f) != *size) {
    free(p);
    p = NULL;
  }
  fclose(f);
  return p;
}

static ubd_image view_of(const image* im) {
  ubd_image v = {im->pixels, im->width, im->height, (ptrdiff_t)im->width * 3, UBD_PIXEL_RGB8};
  return v;
}

static double iou(ubd_box a, ubd_box b) {
  const double x0 = fmax(a.x, b.x), y0 = fmax(a.y, b.y);
  const double x1 = fmin(a.x + a.w, b.x + b.w), y1 = fmin(a.y + a.h, b.y + b.h);
  const double inter = (x1 > x0 && y1 > y0) ? (x1 - x0) * (y1 - y0) : 0;
  return inter / ((double)a.w * a.h + (double)b.w * b.h - inter);
}

static ubd_model* g_det = NULL;
static ubd_model* g_pose = NULL;

static void test_status_and_version(void) {
  CHECK(strcmp(ubd_version(), "0.1.0") == 0);
  CHECK(strcmp(ubd_status_message(UBD_OK), "ok") == 0);
  const ubd_status all[] = {UBD_NULL_POINTER,    UBD_BAD_IMAGE_SIZE,  UBD_BAD_STRIDE,      UBD_BAD_PIXEL_FORMAT,
                            UBD_FRAME_TOO_LARGE, UBD_FRAME_TOO_SMALL, UBD_ARENA_TOO_SMALL, UBD_NOT_INITIALISED,
                            UBD_BAD_CONFIG,      UBD_BAD_MODEL,       UBD_BAD_BOX,         UBD_OUTPUT_TOO_SMALL,
                            UBD_INTERNAL_ERROR,  UBD_FILE_ERROR,      UBD_OUT_OF_MEMORY,   UBD_BAD_ARGUMENT};
  for (size_t i = 0; i < sizeof all / sizeof all[0]; ++i) {
    const char* m = ubd_status_message(all[i]);
    CHECK(m != NULL && strlen(m) > 3 && strcmp(m, "unknown status") != 0);
  }
  CHECK(strcmp(ubd_status_message((ubd_status)77), "unknown status") == 0);
  CHECK(strcmp(ubd_pose_name(UBD_POSE_SW), "SW") == 0);
  CHECK(strcmp(ubd_pose_name(UBD_POSE_NONE), "?") == 0);
}

static void test_models(void) {
  char why[256];
  CHECK_STATUS(ubd_model_open_file(path_of("../models/shipped/acfinria.ubm"), &g_det, why, sizeof why), UBD_OK);
  CHECK_STATUS(ubd_model_open_file(path_of("../models/shipped/pose.ubm"), &g_pose, why, sizeof why), UBD_OK);
  CHECK(ubd_model_kind_of(g_det) == UBD_MODEL_DETECTOR);
  CHECK(ubd_model_kind_of(g_pose) == UBD_MODEL_POSE);

  /* Missing file, garbage, a truncated and a corrupted blob: status plus the reader's reason. */
  ubd_model* m = (ubd_model*)&why; /* must be reset to NULL */
  CHECK_STATUS(ubd_model_open_file(path_of("no/such.ubm"), &m, why, sizeof why), UBD_FILE_ERROR);
  CHECK(m == NULL && strlen(why) > 0);
  size_t size = 0;
  uint8_t* blob = read_file(path_of("../models/shipped/acfinria.ubm"), &size);
  CHECK(blob != NULL && size > 1000);
  if (blob == NULL) return;
  CHECK_STATUS(ubd_model_open_memory(blob, size / 2, &m, why, sizeof why), UBD_BAD_MODEL);
  CHECK(m == NULL && strlen(why) > 0);
  printf("truncated blob: %s\n", why);
  blob[size / 2] ^= 0x5a;
  CHECK_STATUS(ubd_model_open_memory(blob, size, &m, why, sizeof why), UBD_BAD_MODEL);
  CHECK(m == NULL && strlen(why) > 0);
  printf("flipped byte: %s\n", why);
  blob[size / 2] ^= 0x5a;
  static const char garbage[64] = "not a blob";
  CHECK_STATUS(ubd_model_open_memory(garbage, sizeof garbage, &m, why, 8), UBD_BAD_MODEL);
  CHECK(strlen(why) == 7); /* truncated to the caller's buffer */
  CHECK_STATUS(ubd_model_open_memory(NULL, 100, &m, NULL, 0), UBD_NULL_POINTER);
  CHECK_STATUS(ubd_model_open_memory(blob, size, NULL, NULL, 0), UBD_NULL_POINTER);
  CHECK_STATUS(ubd_model_open_file(NULL, &m, NULL, 0), UBD_NULL_POINTER);
  /* The same blob from memory works and detects like the mapped one (checked below). */
  CHECK_STATUS(ubd_model_open_memory(blob, size, &m, why, sizeof why), UBD_OK);
  CHECK(ubd_model_kind_of(m) == UBD_MODEL_DETECTOR);
  ubd_model_close(m);
  ubd_model_close(NULL);
  free(blob);
}

/* test640x480 against the toolbox's acfDetect output (tests/golden/detections_640x480.txt). */
static void test_golden_detections(void) {
  image im;
  CHECK(read_ppm(path_of("golden/test640x480.ppm"), &im));
  FILE* f = fopen(path_of("golden/detections_640x480.txt"), "r");
  CHECK(f != NULL);
  if (f == NULL) return;
  ubd_box ref[8];
  float ref_score[8];
  int refs = 0;
  while (refs < 8 &&
         fscanf(f, "%f %f %f %f %f", &ref[refs].x, &ref[refs].y, &ref[refs].w, &ref[refs].h, &ref_score[refs]) == 5)
    ++refs;
  fclose(f);
  CHECK(refs == 4);

  ubd_detector* det = NULL;
  const size_t before_create = ubd_test_allocation_count();
  CHECK_STATUS(ubd_detector_create(g_det, NULL, 640, 480, &det), UBD_OK);
  if (det == NULL) return;
  if (ubd_test_counts_malloc()) CHECK(ubd_test_allocation_count() > before_create); /* it sees the library's malloc */
  ubd_image v = view_of(&im);
  ubd_detection out[16];
  int count = -1;
  CHECK_STATUS(ubd_detect(det, &v, out, 16, &count), UBD_OK);
  CHECK(count == refs);
  for (int i = 0; i < refs && i < count; ++i) {
    CHECK(iou(out[i].box, ref[i]) > 0.999);
    CHECK(fabs(out[i].score - ref_score[i]) <= 1e-3 * fabs(ref_score[i]) + 1e-4);
    CHECK(out[i].pose == UBD_POSE_NONE); /* no pose model */
    /* a pedestrian box: its upper body is the top w x w square */
    CHECK(out[i].upper_body.x == out[i].box.x && out[i].upper_body.y == out[i].box.y &&
          out[i].upper_body.w == out[i].box.w && out[i].upper_body.h == out[i].box.w);
  }
  /* Too small an output array: the best ones, the full count, a status. */
  ubd_detection two[2];
  CHECK_STATUS(ubd_detect(det, &v, two, 2, &count), UBD_OUTPUT_TOO_SMALL);
  CHECK(count == refs && two[0].score == out[0].score && two[1].score == out[1].score);
  CHECK_STATUS(ubd_detect(det, &v, NULL, 0, &count), UBD_OUTPUT_TOO_SMALL);
  CHECK(count == refs);
  CHECK(ubd_detector_last_detect_ms(det) > 0);

  /* Scalar kernels give the same boxes (the ISAs are bit-exact). */
  const char* best = ubd_active_isa();
  char best_name[16];
  snprintf(best_name, sizeof best_name, "%s", best);
  CHECK_STATUS(ubd_set_isa("scalar"), UBD_OK);
  CHECK(strcmp(ubd_active_isa(), "scalar") == 0);
  ubd_detection scalar[16];
  CHECK_STATUS(ubd_detect(det, &v, scalar, 16, &count), UBD_OK);
  CHECK(count == refs);
  for (int i = 0; i < refs && i < count; ++i)
    CHECK(scalar[i].box.x == out[i].box.x && scalar[i].box.y == out[i].box.y && scalar[i].score == out[i].score);
  CHECK_STATUS(ubd_set_isa(best_name), UBD_OK);
  CHECK_STATUS(ubd_set_isa("mmx"), UBD_BAD_ARGUMENT);
  CHECK_STATUS(ubd_set_isa(NULL), UBD_NULL_POINTER);
  CHECK(strcmp(ubd_active_isa(), best_name) == 0);
  ubd_detector_destroy(det);
  free(im.pixels);
}

/* The shipped Penn-Fudan sample with the pose model, in a caller arena at an odd address. */
static void test_sample_with_pose_no_allocation(void) {
  image im;
  CHECK(read_ppm(path_of("golden/pennfudan_FudanPed00047.ppm"), &im));
  const size_t bytes = ubd_detector_arena_bytes(g_det, g_pose, 640, 640);
  CHECK(bytes > ubd_detector_arena_bytes(g_det, NULL, 640, 640));
  CHECK(bytes > 0);
  uint8_t* buffer = malloc(bytes + 1);
  ubd_detector* det = NULL;
  CHECK_STATUS(ubd_detector_init(g_det, g_pose, 640, 640, buffer + 1, bytes - 1, &det), UBD_ARENA_TOO_SMALL);
  CHECK(det == NULL);
  CHECK_STATUS(ubd_detector_init(g_det, g_pose, 640, 640, buffer + 1, bytes, &det), UBD_OK);
  if (det == NULL) return;
  CHECK(ubd_detector_max_detections(det) >= 1000);
  CHECK((uint8_t*)det >= buffer && (uint8_t*)det < buffer + bytes);

  ubd_image v = view_of(&im);
  ubd_detection out[32];
  int count = 0;
  CHECK_STATUS(ubd_detect(det, &v, out, 32, &count), UBD_OK);
  CHECK(count >= 1);
  int posed = 0;
  for (int i = 0; i < count && i < 32; ++i) {
    printf("sample: %.1f %.1f %.1f %.1f score %.2f pose %s\n", out[i].box.x, out[i].box.y, out[i].box.w, out[i].box.h,
           out[i].score, ubd_pose_name(out[i].pose));
    CHECK(i == 0 || out[i].score <= out[i - 1].score);
    if (out[i].pose != UBD_POSE_NONE) {
      ++posed;
      int best = 0;
      for (int k = 1; k < UBD_POSE_CLASS_COUNT; ++k)
        if (out[i].pose_scores[k] > out[i].pose_scores[best]) best = k;
      CHECK(best == out[i].pose);
    }
  }
  CHECK(posed >= 1);

  /* Same frame through a row stride larger than a row, as BGR: same detections. */
  const int w = im.width, h = im.height;
  const ptrdiff_t stride = (ptrdiff_t)w * 3 + 40;
  uint8_t* bgr = malloc((size_t)stride * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) bgr[y * stride + x * 3 + c] = im.pixels[((size_t)y * w + x) * 3 + 2 - c];
  ubd_image vb = {bgr, w, h, stride, UBD_PIXEL_BGR8};
  ubd_detection outb[32];
  int countb = 0;

  const size_t before = ubd_test_allocation_count();
  for (int round = 0; round < 3; ++round) {
    CHECK_STATUS(ubd_detect(det, &vb, outb, 32, &countb), UBD_OK);
    CHECK_STATUS(ubd_detect(det, &v, out, 32, &count), UBD_OK);
  }
  const size_t allocations = ubd_test_allocation_count() - before;
  CHECK(allocations == 0);
  printf("heap allocations in 6 ubd_detect calls with pose: %zu\n", allocations);
  CHECK(countb == count);
  for (int i = 0; i < count && i < countb && i < 32; ++i)
    CHECK(outb[i].box.x == out[i].box.x && outb[i].score == out[i].score && outb[i].pose == out[i].pose);

  /* Bad frames: a status each, no detections, and the detector still works afterwards. */
  ubd_image bad = v;
  bad.data = NULL;
  CHECK_STATUS(ubd_detect(det, &bad, out, 32, &count), UBD_NULL_POINTER);
  CHECK(count == 0);
  bad = v;
  bad.width = 0;
  CHECK_STATUS(ubd_detect(det, &bad, out, 32, &count), UBD_BAD_IMAGE_SIZE);
  bad = v;
  bad.stride = w * 3 - 1;
  CHECK_STATUS(ubd_detect(det, &bad, out, 32, &count), UBD_BAD_STRIDE);
  bad = v;
  bad.format = (ubd_pixel_format)9;
  CHECK_STATUS(ubd_detect(det, &bad, out, 32, &count), UBD_BAD_PIXEL_FORMAT);
  bad = v;
  bad.height = 641; /* beyond the detector's maximum */
  bad.width = 100;
  CHECK_STATUS(ubd_detect(det, &bad, out, 32, &count), UBD_FRAME_TOO_LARGE);
  bad = v;
  bad.width = 20; /* smaller than the 41 x 100 window */
  bad.height = 20;
  CHECK_STATUS(ubd_detect(det, &bad, out, 32, &count), UBD_FRAME_TOO_SMALL);
  CHECK_STATUS(ubd_detect(det, &v, NULL, 32, &count), UBD_NULL_POINTER);
  CHECK_STATUS(ubd_detect(det, &v, out, -1, &count), UBD_BAD_CONFIG);
  CHECK_STATUS(ubd_detect(det, NULL, out, 32, &count), UBD_NULL_POINTER);
  CHECK_STATUS(ubd_detect(NULL, &v, out, 32, &count), UBD_NULL_POINTER);
  CHECK_STATUS(ubd_detect(det, &v, out, 32, NULL), UBD_NULL_POINTER);
  CHECK_STATUS(ubd_detect(det, &v, out, 32, &count), UBD_OK);
  CHECK(count == countb);

  ubd_detector_destroy(det); /* caller arena: not freed by the library */
  free(buffer);
  free(bgr);
  free(im.pixels);
}

static void test_bad_detector_arguments(void) {
  ubd_detector* det = NULL;
  uint8_t small[256];
  CHECK(ubd_detector_arena_bytes(NULL, NULL, 640, 480) == 0);
  CHECK(ubd_detector_arena_bytes(g_pose, NULL, 640, 480) == 0); /* wrong kind */
  CHECK(ubd_detector_arena_bytes(g_det, g_det, 640, 480) == 0); /* wrong kind */
  CHECK(ubd_detector_arena_bytes(g_det, NULL, 0, 480) == 0);
  CHECK(ubd_detector_arena_bytes(g_det, NULL, 1 << 30, 1 << 30) == 0);
  CHECK_STATUS(ubd_detector_create(g_pose, NULL, 640, 480, &det), UBD_BAD_ARGUMENT);
  CHECK_STATUS(ubd_detector_create(g_det, g_det, 640, 480, &det), UBD_BAD_ARGUMENT);
  CHECK_STATUS(ubd_detector_create(NULL, NULL, 640, 480, &det), UBD_NULL_POINTER);
  CHECK_STATUS(ubd_detector_create(g_det, NULL, 640, 480, NULL), UBD_NULL_POINTER);
  CHECK_STATUS(ubd_detector_create(g_det, NULL, -5, 480, &det), UBD_BAD_IMAGE_SIZE);
  CHECK_STATUS(ubd_detector_create(g_det, NULL, 1 << 30, 1 << 30, &det), UBD_BAD_CONFIG);
  CHECK_STATUS(ubd_detector_init(g_det, NULL, 640, 480, small, sizeof small, &det), UBD_ARENA_TOO_SMALL);
  CHECK_STATUS(ubd_detector_init(g_det, NULL, 640, 480, NULL, 1u << 30, &det), UBD_NULL_POINTER);
  CHECK(det == NULL);
  ubd_detector_destroy(NULL);
  CHECK(ubd_detector_max_detections(NULL) == 0);
}

/* A worker pool in C: task 0 on the calling thread, every other task on a thread of its own
 * (started per call: simple, and the pool's own cost, not the library's). */
typedef struct {
  ubd_task_fn task;
  void* context;
  int index;
} pool_job;

static void* run_pool_job(void* arg) {
  pool_job* job = arg;
  job->task(job->context, job->index);
  return NULL;
}

static void pthread_pool(void* pool_context, int task_count, ubd_task_fn task, void* task_context) {
  (void)pool_context;
  pthread_t threads[64];
  pool_job jobs[64];
  for (int i = 1; i < task_count; ++i) {
    jobs[i] = (pool_job){task, task_context, i};
    if (pthread_create(&threads[i], NULL, run_pool_job, &jobs[i]) != 0) {
      threads[i] = 0;
      task(task_context, i); /* no thread: run it here, still once */
    }
  }
  task(task_context, 0);
  for (int i = 1; i < task_count; ++i)
    if (threads[i] != 0) pthread_join(threads[i], NULL);
}

/* Every task on the calling thread, last first; counts its calls. */
static void reversed_pool(void* pool_context, int task_count, ubd_task_fn task, void* task_context) {
  ++*(int*)pool_context;
  for (int i = task_count - 1; i >= 0; --i) task(task_context, i);
}

static int same_detections(const ubd_detection* a, int na, const ubd_detection* b, int nb) {
  if (na != nb) return 0;
  for (int i = 0; i < na; ++i)
    if (memcmp(&a[i].box, &b[i].box, sizeof a[i].box) != 0 || a[i].score != b[i].score || a[i].pose != b[i].pose)
      return 0;
  return 1;
}

static void test_worker_pool(void) {
  image im;
  CHECK(read_ppm(path_of("golden/test640x480.ppm"), &im));
  ubd_image v = view_of(&im);
  ubd_detector* plain = NULL;
  CHECK_STATUS(ubd_detector_create(g_det, g_pose, 640, 480, &plain), UBD_OK);
  ubd_detection want[64], got[64];
  int want_count = 0, got_count = 0;
  CHECK_STATUS(ubd_detect(plain, &v, want, 64, &want_count), UBD_OK);
  CHECK(want_count >= 1);
  CHECK(ubd_detector_arena_bytes_workers(g_det, g_pose, 640, 480, 1) ==
        ubd_detector_arena_bytes(g_det, g_pose, 640, 480));
  CHECK(ubd_detector_arena_bytes_workers(g_det, g_pose, 640, 480, 2) >
        ubd_detector_arena_bytes_workers(g_det, g_pose, 640, 480, 1));
  CHECK(ubd_detector_arena_bytes_workers(g_det, g_pose, 640, 480, 0) == 0);
  CHECK(ubd_detector_arena_bytes_workers(g_det, g_pose, 640, 480, 65) == 0);
  ubd_detector* bad = NULL;
  CHECK_STATUS(ubd_detector_create_workers(g_det, g_pose, 640, 480, 0, &bad), UBD_BAD_CONFIG);
  CHECK_STATUS(ubd_detector_set_parallel_for(NULL, pthread_pool, NULL), UBD_NULL_POINTER);

  for (int workers = 1; workers <= 4; ++workers) {
    const size_t bytes = ubd_detector_arena_bytes_workers(g_det, g_pose, 640, 480, workers);
    uint8_t* buffer = malloc(bytes);
    ubd_detector* det = NULL;
    CHECK_STATUS(ubd_detector_init_workers(g_det, g_pose, 640, 480, workers, buffer, bytes, &det), UBD_OK);
    if (det == NULL) {
      free(buffer);
      continue;
    }
    CHECK_STATUS(ubd_detector_set_parallel_for(det, pthread_pool, NULL), UBD_OK);
    for (int round = 0; round < 2; ++round) {
      CHECK_STATUS(ubd_detect(det, &v, got, 64, &got_count), UBD_OK);
      CHECK(same_detections(want, want_count, got, got_count));
    }
    int calls = 0;
    CHECK_STATUS(ubd_detector_set_parallel_for(det, reversed_pool, &calls), UBD_OK);
    const size_t before = ubd_test_allocation_count();
    CHECK_STATUS(ubd_detect(det, &v, got, 64, &got_count), UBD_OK);
    CHECK(ubd_test_allocation_count() == before);
    CHECK(same_detections(want, want_count, got, got_count));
    CHECK(workers == 1 ? calls == 0 : calls > 0); /* one lane: nothing to hand out */
    CHECK_STATUS(ubd_detector_set_parallel_for(det, NULL, NULL), UBD_OK);
    CHECK_STATUS(ubd_detect(det, &v, got, 64, &got_count), UBD_OK);
    CHECK(same_detections(want, want_count, got, got_count));
    ubd_detector_destroy(det);
    free(buffer);
  }
  ubd_detector_destroy(plain);
  free(im.pixels);
}

int main(void) {
  test_status_and_version();
  test_models();
  if (g_det != NULL && g_pose != NULL) {
    test_golden_detections();
    test_sample_with_pose_no_allocation();
    test_bad_detector_arguments();
    test_worker_pool();
  }
  ubd_model_close(g_pose);
  ubd_model_close(g_det);
  if (g_failures != 0) {
    fprintf(stderr, "capi_test: %d check(s) failed\n", g_failures);
    return 1;
  }
  printf("capi_test: all checks passed\n");
  return 0;
}
