#include "models/trainer/positive_box_csv.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace ubd::train {
namespace {

// Above this a coordinate is no pixel position of any crop, and as a float it would lose the
// fractional pixel the CSVs carry.
constexpr double kMaxCoordinate = 1e7;

bool parse_number(const std::string& field, float* out) {
  const char* s = field.c_str();
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  while (end && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
  if (end == s || *end != '\0' || !std::isfinite(v) || std::abs(v) > kMaxCoordinate) return false;
  *out = static_cast<float>(v);
  return true;
}

std::string trimmed(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// Parses one data line into *box (path and person); false with *why on a malformed line.
bool parse_line(const std::string& line, const std::string& root, PositiveBox* box, std::string* why) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) f.push_back(trimmed(item));
  if (!line.empty() && line.back() == ',') f.push_back("");
  if (f.size() != 5) return *why = "expected 5 fields file,x,y,w,h, got " + std::to_string(f.size()), false;
  if (f[0].empty()) return *why = "empty file name", false;
  float v[4];
  static const char* const kNames[] = {"x", "y", "w", "h"};
  for (int k = 0; k < 4; ++k)
    if (!parse_number(f[static_cast<std::size_t>(k + 1)], &v[k]))
      return *why = std::string(kNames[k]) + " is not a finite number: '" + f[static_cast<std::size_t>(k + 1)] + "'",
             false;
  if (v[2] < 1.f || v[3] < 1.f) return *why = "box width and height must be at least 1 pixel", false;
  box->path = (f[0][0] == '/' || root.empty()) ? f[0] : root + "/" + f[0];
  box->person = Box{v[0], v[1], v[2], v[3]};
  return true;
}

}  // namespace

bool read_positive_box_csv(std::istream& in, const std::string& csv_name, const std::string& root, int max_boxes,
                           const PositiveBoxCheck& check, std::vector<PositiveBox>* out, std::string* error) {
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string t = trimmed(line);
    if (t.empty() || t[0] == '#' || (n == 1 && t == "file,x,y,w,h")) continue;
    if (max_boxes > 0 && static_cast<int>(out->size()) >= max_boxes) return true;
    PositiveBox box;
    std::string why;
    if (!parse_line(t, root, &box, &why) || (check && !check(&box, &why)))
      return *error = csv_name + ":" + std::to_string(n) + ": " + why, false;
    out->push_back(box);
  }
  if (in.bad()) return *error = "error reading " + csv_name, false;
  return true;
}

}  // namespace ubd::train
