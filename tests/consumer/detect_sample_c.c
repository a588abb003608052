/* detect_sample through the C API (libubd): same output lines "x y w h score", plus the pose
 * with `--pose` (after the image: detect_sample_c IMAGE.ppm [MODEL_DIR] [--pose]). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/capi/ubd.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: detect_sample_c IMAGE.ppm [MODEL_DIR] [--pose]\n");
    return 2;
  }
  const char* dir = argc > 2 && strcmp(argv[2], "--pose") != 0 ? argv[2] : UBD_MODEL_DIR;
  const int with_pose = strcmp(argv[argc - 1], "--pose") == 0;
  char path[4096], why[256];
  ubd_model* model = NULL;
  ubd_model* pose = NULL;
  snprintf(path, sizeof path, "%s/acfinria.ubm", dir);
  if (ubd_model_open_file(path, &model, why, sizeof why) != UBD_OK) {
    fprintf(stderr, "%s: %s\n", path, why);
    return 1;
  }
  snprintf(path, sizeof path, "%s/pose.ubm", dir);
  if (with_pose && ubd_model_open_file(path, &pose, why, sizeof why) != UBD_OK) {
    fprintf(stderr, "%s: %s\n", path, why);
    return 1;
  }
  FILE* f = fopen(argv[1], "rb");
  int w = 0, h = 0, maxval = 0;
  if (f == NULL || fscanf(f, "P6 %d %d %d", &w, &h, &maxval) != 3 || maxval != 255 || fgetc(f) == EOF) {
    fprintf(stderr, "%s: not a binary PPM\n", argv[1]);
    return 1;
  }
  const size_t n = (size_t)w * h * 3;
  uint8_t* pixels = malloc(n);
  if (pixels == NULL || fread(pixels, 1, n, f) != n) {
    fprintf(stderr, "%s: truncated\n", argv[1]);
    return 1;
  }
  fclose(f);

  ubd_detector* det = NULL;
  ubd_status s = ubd_detector_create(model, pose, w, h, &det);
  ubd_detection found[256];
  int count = 0;
  if (s == UBD_OK) {
    const ubd_image frame = {pixels, w, h, (ptrdiff_t)w * 3, UBD_PIXEL_RGB8};
    s = ubd_detect(det, &frame, found, 256, &count);
  }
  if (s != UBD_OK) {
    fprintf(stderr, "detect: %s\n", ubd_status_message(s));
    return 1;
  }
  for (int i = 0; i < count; ++i) {
    const ubd_detection* d = &found[i];
    if (with_pose)
      printf("%.3f %.3f %.3f %.3f %.4f %s\n", d->box.x, d->box.y, d->box.w, d->box.h, d->score, ubd_pose_name(d->pose));
    else printf("%.3f %.3f %.3f %.3f %.4f\n", d->box.x, d->box.y, d->box.w, d->box.h, d->score);
  }
  ubd_detector_destroy(det);
  ubd_model_close(pose);
  ubd_model_close(model);
  free(pixels);
  return 0;
}
