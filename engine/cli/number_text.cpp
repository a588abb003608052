#include "engine/cli/number_text.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace ubd::cli {
namespace {

// strtod and strtol skip leading white space themselves; an option value with it is a typo.
bool starts_like_a_number(const std::string& text) {
  return !text.empty() && !std::isspace(static_cast<unsigned char>(text[0]));
}

// Splits at every comma, keeping empty items so that the item parser refuses them.
template <typename T, typename ParseItem>
bool parse_list(const std::string& text, std::vector<T>* out, ParseItem parse_item) {
  out->clear();
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = text.find(',', begin);
    T v{};
    if (!parse_item(text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin), &v)) {
      out->clear();
      return false;
    }
    out->push_back(v);
    if (comma == std::string::npos) return true;
    begin = comma + 1;
  }
}

}  // namespace

bool parse_double(const std::string& text, double* out, double lo, double hi) {
  if (!starts_like_a_number(text)) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || !(v >= lo && v <= hi)) return false;
  *out = v;
  return true;
}

bool parse_int(const std::string& text, int* out, int lo, int hi) {
  if (!starts_like_a_number(text)) return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE || v < lo || v > hi) return false;
  *out = static_cast<int>(v);
  return true;
}

bool parse_double_list(const std::string& text, std::vector<double>* out, double lo, double hi) {
  return parse_list(text, out, [&](const std::string& item, double* v) { return parse_double(item, v, lo, hi); });
}

bool parse_int_list(const std::string& text, std::vector<int>* out, int lo, int hi) {
  return parse_list(text, out, [&](const std::string& item, int* v) { return parse_int(item, v, lo, hi); });
}

bool parse_name_list(const std::string& text, std::vector<std::string>* out) {
  return parse_list(text, out, [](const std::string& item, std::string* v) {
    *v = item;
    return !item.empty();
  });
}

}  // namespace ubd::cli
