// libFuzzer target: the CSV reader of `ubd classify --boxes` (engine/cli/box_csv.h). Every row it
// accepts has finite box values, and a rejected file always says why.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "engine/cli/box_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<ubd::cli::BoxRow> rows;
  std::string error;
  if (!ubd::cli::parse_boxes(in, "fuzz/boxes.csv", &rows, &error)) {
    if (error.empty()) std::abort();
    return 0;
  }
  for (const ubd::cli::BoxRow& r : rows)
    if (!std::isfinite(r.box.x) || !std::isfinite(r.box.y) || !std::isfinite(r.box.w) || !std::isfinite(r.box.h))
      std::abort();
  return 0;
}
