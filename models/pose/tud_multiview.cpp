#include "models/pose/tud_multiview.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "engine/cli/input_file.h"
#include "engine/pose/pose_class.h"

namespace ubd::pose {
namespace {

// Text between <tag> and </tag> starting the search at *pos, within [*pos, limit).
// Advances *pos past the closing tag. False when absent.
bool next_element(const std::string& xml, const std::string& tag, std::size_t* pos, std::size_t limit,
                  std::string* content) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const std::size_t a = xml.find(open, *pos);
  if (a == std::string::npos || a >= limit) return false;
  const std::size_t b = xml.find(close, a + open.size());
  if (b == std::string::npos || b + close.size() > limit) return false;
  *content = xml.substr(a + open.size(), b - a - open.size());
  *pos = b + close.size();
  return true;
}

std::string trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const std::size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

bool parse_number(const std::string& element, const std::string& tag, float* out) {
  std::size_t pos = 0;
  std::string text;
  if (!next_element(element, tag, &pos, element.size(), &text)) return false;
  text = trim(text);
  char* end = nullptr;
  *out = std::strtof(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

}  // namespace

TudClassMap default_tud_class_map() {
  using C = PoseClass;
  const C order[8] = {C::E, C::NE, C::N, C::NW, C::W, C::SW, C::S, C::SE};
  TudClassMap m{};
  for (int i = 0; i < 8; ++i) m[i] = static_cast<int>(order[i]);
  return m;
}

bool parse_tud_class_map(const std::string& text, TudClassMap* out) {
  std::stringstream ss(text);
  std::string name;
  int i = 0;
  TudClassMap m{};
  while (std::getline(ss, name, ',')) {
    if (i >= 8) return false;
    const int k = parse_pose_class(trim(name).c_str());
    if (k < 0) return false;
    m[i++] = k;
  }
  if (i != 8) return false;
  *out = m;
  return true;
}

bool read_tud_annotation_list(const std::string& root, const std::string& list_file, int list_class,
                              const TudClassMap& map, int first_group, std::vector<PoseSample>* out,
                              std::string* error) {
  const std::string path = root + "/" + list_file;
  std::string xml;
  if (!cli::read_whole_file(path, &xml, error)) return false;
  if (xml.find("<annotationlist>") == std::string::npos) {
    *error = path + ": not an annotation list (no <annotationlist>)";
    return false;
  }
  int group = first_group;
  std::size_t pos = 0;
  std::string annotation;
  int index = 0;
  while (next_element(xml, "annotation", &pos, xml.size(), &annotation)) {
    ++index;
    const std::string where = path + ": annotation " + std::to_string(index);
    std::size_t p = 0;
    std::string image, name;
    if (!next_element(annotation, "image", &p, annotation.size(), &image)) {
      *error = where + ": no <image>";
      return false;
    }
    std::size_t q = 0;
    if (!next_element(image, "name", &q, image.size(), &name) || trim(name).empty()) {
      *error = where + ": no image <name>";
      return false;
    }
    std::string rect;
    while (next_element(annotation, "annorect", &p, annotation.size(), &rect)) {
      float x1, y1, x2, y2;
      if (!parse_number(rect, "x1", &x1) || !parse_number(rect, "y1", &y1) || !parse_number(rect, "x2", &x2) ||
          !parse_number(rect, "y2", &y2)) {
        *error = where + ": annorect without numeric x1/y1/x2/y2";
        return false;
      }
      int id = list_class;
      std::string silhouette;
      std::size_t r = 0;
      if (next_element(rect, "silhouette", &r, rect.size(), &silhouette)) {
        float own = 0;
        if (!parse_number(silhouette, "id", &own)) {
          *error = where + ": <silhouette> without a numeric <id>";
          return false;
        }
        if (list_class != 0 && static_cast<int>(own) != list_class) {
          *error = where + ": silhouette id " + std::to_string(static_cast<int>(own)) + " in the list of class " +
                   std::to_string(list_class);
          return false;
        }
        id = static_cast<int>(own);
      }
      if (id < 1 || id > 8) {
        *error = where + ": viewpoint id " + std::to_string(id) + " outside 1..8";
        return false;
      }
      // Corners may come in either order in hand-made lists.
      const float top = std::min(y1, y2), height = std::abs(y2 - y1);
      if (height <= 0 || x1 == x2) {
        *error = where + ": empty box";
        return false;
      }
      PoseSample s;
      s.image = root + "/" + trim(name);
      s.box = upper_body_square((x1 + x2) / 2, top, height);
      s.label = map[id - 1];
      s.source = PoseSource::kTud;
      s.group = group++;
      out->push_back(s);
    }
  }
  return true;
}

bool read_tud_split(const std::string& root, TudSplit split, const TudClassMap& map, int first_group,
                    std::vector<PoseSample>* out, std::string* error) {
  if (split == TudSplit::kTrain) {
    for (int k = 1; k <= 8; ++k) {
      const int next = std::max(first_group, max_group(*out) + 1);
      if (!read_tud_annotation_list(root, "viewpoints_train" + std::to_string(k) + ".al", k, map, next, out, error))
        return false;
    }
    return true;
  }
  const std::string list = split == TudSplit::kValidate ? "viewpoints_validate.al" : "viewpoints_test.al";
  return read_tud_annotation_list(root, list, 0, map, first_group, out, error);
}

}  // namespace ubd::pose
