// libFuzzer target: the line reader of the trainer's positive-box CSVs (`train-detector --pos-boxes`,
// models/trainer/positive_box_csv.h). Every box it accepts has finite coordinates within the declared
// magnitude, a size of at least 1 pixel and a non-empty path with the root applied to relative names;
// a refused file names the CSV and line. The first input byte picks the box limit (0-3) so that
// the early stop is exercised as well; the rest is the CSV.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "models/trainer/positive_box_csv.h"

namespace {

bool coordinate_ok(float v) { return std::isfinite(v) && std::abs(v) <= 1e7f; }

// Called for every parsed box before it is kept: the parser's own guarantees.
bool check_parsed(ubd::train::PositiveBox* box, std::string* why) {
  const ubd::Box& p = box->person;
  if (!coordinate_ok(p.x) || !coordinate_ok(p.y) || !coordinate_ok(p.w) || !coordinate_ok(p.h)) std::abort();
  if (p.w < 1.f || p.h < 1.f) std::abort();
  if (box->path.empty()) std::abort();
  if (box->path[0] != '/' && box->path.compare(0, 5, "root/") != 0) std::abort();
  // Refusing here too exercises the reader's error path from a check.
  if (box->path.find("refuse") != std::string::npos) return *why = "refused by the check", false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int max_boxes = data[0] & 3;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::istringstream in(text);
  std::vector<ubd::train::PositiveBox> boxes;
  std::string error;
  if (!ubd::train::read_positive_box_csv(in, "fuzz.csv", "root", max_boxes, check_parsed, &boxes, &error)) {
    if (error.compare(0, 9, "fuzz.csv:") != 0) std::abort();
    return 0;
  }
  if (max_boxes > 0 && static_cast<int>(boxes.size()) > max_boxes) std::abort();
  return 0;
}
