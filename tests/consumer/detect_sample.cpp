// Detections of the shipped AcfInria model on a PPM image through the C++ engine, one line
// "x y w h score" each: `detect_sample IMAGE.ppm [MODEL.ubm]` (default: UBD_MODEL_DIR).
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/detect/detector.h"
#include "platform/file_map.h"

namespace {

bool read_ppm(const char* path, int* w, int* h, std::vector<std::uint8_t>* pixels) {
  std::FILE* f = std::fopen(path, "rb");
  if (f == nullptr) return false;
  int maxval = 0;
  bool ok = std::fscanf(f, "P6 %d %d %d", w, h, &maxval) == 3 && maxval == 255 && std::fgetc(f) != EOF;
  if (ok) {
    pixels->resize(static_cast<std::size_t>(*w) * *h * 3);
    ok = std::fread(pixels->data(), 1, pixels->size(), f) == pixels->size();
  }
  std::fclose(f);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: detect_sample IMAGE.ppm [MODEL.ubm]\n");
    return 2;
  }
  const std::string model_path = argc > 2 ? argv[2] : std::string(UBD_MODEL_DIR) + "/acfinria.ubm";
  ubd::MappedFile file;
  if (!file.open(model_path.c_str())) {
    std::fprintf(stderr, "%s: %s\n", model_path.c_str(), file.error().c_str());
    return 1;
  }
  ubd::DetectorModel model;
  if (model.open(file.data(), file.size()) != ubd::Status::kOk) {
    std::fprintf(stderr, "%s: %s\n", model_path.c_str(), model.error());
    return 1;
  }
  int w = 0, h = 0;
  std::vector<std::uint8_t> pixels;
  if (!read_ppm(argv[1], &w, &h, &pixels)) {
    std::fprintf(stderr, "%s: not a binary PPM\n", argv[1]);
    return 1;
  }
  std::vector<std::uint8_t> arena(ubd::Detector::arena_bytes(model, w, h));
  ubd::Detector detector;
  ubd::Status s = detector.init(model, w, h, arena.data(), arena.size());
  ubd::Detections found;
  if (s == ubd::Status::kOk)
    s = detector.detect(
        ubd::ImageView{pixels.data(), w, h, static_cast<std::ptrdiff_t>(w) * 3, ubd::PixelFormat::kRgb8}, &found);
  if (s != ubd::Status::kOk) {
    std::fprintf(stderr, "detect: %s\n", ubd::status_message(s));
    return 1;
  }
  for (int i = 0; i < found.count; ++i) {
    const ubd::Detection& d = found.items[i];
    std::printf("%.3f %.3f %.3f %.3f %.4f\n", d.box.x, d.box.y, d.box.w, d.box.h, d.score);
  }
  return 0;
}
