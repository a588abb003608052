// libFuzzer target: the toolbox MAT importer on arbitrary bytes. The structural pre-check
// (models/importer/mat_precheck.h) runs on the bytes; a file it passes goes through libmatio and
// the importer (import_toolbox_detector) from a temporary file, so a matio allocation driven by a
// claimed dimension shows as an out-of-memory report (run with -malloc_limit_mb / -rss_limit_mb).
// An imported model is turned into a blob and must then open as a detector model.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/detect/detector_model.h"
#include "models/format/detector_blob.h"
#include "models/importer/mat_precheck.h"
#include "models/importer/toolbox_importer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  std::string error;
  if (!ubd::mat::precheck_mat_bytes(bytes.data(), bytes.size(), &error)) return 0;
  static const std::string path = "/tmp/ubd_mat_fuzz_" + std::to_string(getpid()) + ".mat";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  ubd::DetectorModelData model;
  ubd::ToolboxImportReport report;
  if (ubd::import_toolbox_detector(path, &model, &report, &error)) {
    const std::vector<std::uint8_t> blob = ubd::build_detector_blob(model, &error);
    if (!blob.empty()) {
      std::vector<std::uint64_t> aligned(blob.size() / 8 + 1);
      std::memcpy(aligned.data(), blob.data(), blob.size());
      ubd::DetectorModel view;
      if (view.open(aligned.data(), blob.size()) != ubd::Status::kOk) std::abort();  // the writer's blob must read
    }
  }
  return 0;
}
