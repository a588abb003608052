#include "models/eval/image_box_csv.h"

#include <cstdio>
#include <fstream>

namespace ubd::eval {
namespace {

constexpr int kMaxNumbers = 8;

// `numbers` comma-separated floats from `text` (as sscanf's "%f,%f,..."); false if fewer parse.
bool parse_numbers(const char* text, int numbers, float* values) {
  for (int i = 0; i < numbers; ++i) {
    if (i > 0) {
      if (*text != ',') return false;
      ++text;
    }
    int used = 0;
    if (std::sscanf(text, "%f%n", &values[i], &used) != 1) return false;
    text += used;
  }
  return true;
}

}  // namespace

bool read_image_box_csv(const std::string& path, const char* what, const char* layout, int numbers,
                        const ImageCsvRow& row, std::string* error) {
  if (numbers < 1 || numbers > kMaxNumbers) {
    *error = "read_image_box_csv: bad number count";
    return false;
  }
  std::ifstream in(path);
  if (!in) {
    *error = std::string("cannot open ") + what + " " + path;
    return false;
  }
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::size_t comma = line.find(',');
    float values[kMaxNumbers];
    if (comma == std::string::npos || !parse_numbers(line.c_str() + comma + 1, numbers, values)) {
      if (line_no == 1) continue;  // header
      *error = path + ":" + std::to_string(line_no) + ": expected " + layout;
      return false;
    }
    if (!row(line.substr(0, comma), values, line_no, error)) return false;
  }
  return true;
}

}  // namespace ubd::eval
