// PASCAL v1.00 annotation text: only three kinds of line matter here (image file name, image
// size, one bounding-box line per object); everything else is comment or label text.
#include "models/eval/annotation.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ubd::eval {
namespace fs = std::filesystem;

namespace {

// Text between the first pair of double quotes after `from`, or "".
std::string quoted_after(const std::string& line, std::size_t from) {
  const std::size_t a = line.find('"', from);
  if (a == std::string::npos) return "";
  const std::size_t b = line.find('"', a + 1);
  if (b == std::string::npos) return "";
  return line.substr(a + 1, b - a - 1);
}

std::string resolve_image(const std::string& named, const std::string& root) {
  if (named.empty()) return "";
  const fs::path r(root);
  const fs::path base = fs::path(named).filename();
  const fs::path candidates[] = {r / named, r.parent_path() / named, r / "PNGImages" / base, r / "pos" / base,
                                 r / base};
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c.string();
  }
  return "";
}

}  // namespace

bool read_pascal_annotation(const std::string& path, const std::string& image_root, AnnotatedImage* out,
                            std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = "cannot open annotation file " + path;
    return false;
  }
  AnnotatedImage img;
  img.annotation_path = path;
  std::string named_image;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // INRIA files use CRLF
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("Image filename", 0) == 0) {
      named_image = quoted_after(line, 0);
    } else if (line.rfind("Image size", 0) == 0) {
      const std::size_t colon = line.find(':');
      int c = 0;
      if (colon == std::string::npos ||
          std::sscanf(line.c_str() + colon + 1, " %d x %d x %d", &img.width, &img.height, &c) < 2) {
        *error = path + ":" + std::to_string(line_no) + ": unreadable image size";
        return false;
      }
    } else if (line.rfind("Bounding box for object", 0) == 0) {
      const std::size_t key = line.find("(Xmax, Ymax)");
      const std::size_t colon = key == std::string::npos ? key : line.find(':', key);
      int x0, y0, x1, y1;
      if (colon == std::string::npos ||
          std::sscanf(line.c_str() + colon + 1, " (%d , %d ) - (%d , %d )", &x0, &y0, &x1, &y1) != 4) {
        *error = path + ":" + std::to_string(line_no) + ": unreadable bounding box";
        return false;
      }
      if (x1 < x0 || y1 < y0) {
        *error = path + ":" + std::to_string(line_no) + ": empty bounding box";
        return false;
      }
      // 1-based inclusive pixels -> 0-based continuous region [x0-1, x1] x [y0-1, y1].
      img.persons.push_back(Box{static_cast<float>(x0 - 1), static_cast<float>(y0 - 1), static_cast<float>(x1 - x0 + 1),
                                static_cast<float>(y1 - y0 + 1)});
    }
  }
  if (img.width <= 0 || img.height <= 0) {
    *error = path + ": no image size line";
    return false;
  }
  img.image_path = resolve_image(named_image, image_root);
  *out = std::move(img);
  return true;
}

bool read_pascal_dataset(const std::string& root, std::vector<AnnotatedImage>* out, std::string* error) {
  out->clear();
  fs::path ann_dir;
  for (const char* name : {"Annotation", "annotations", "Annotations"}) {
    std::error_code ec;
    if (fs::is_directory(fs::path(root) / name, ec)) {
      ann_dir = fs::path(root) / name;
      break;
    }
  }
  if (ann_dir.empty()) {
    *error = "no Annotation/ folder in " + root;
    return false;
  }
  // The list names images or annotation files; either way its stems select the annotations.
  std::vector<std::string> stems;
  std::ifstream list(fs::path(root) / "list.txt");
  if (list) {
    std::string line;
    while (std::getline(list, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty()) stems.push_back(fs::path(line).stem().string());
    }
  } else {
    for (const auto& e : fs::directory_iterator(ann_dir))
      if (e.path().extension() == ".txt") stems.push_back(e.path().stem().string());
    std::sort(stems.begin(), stems.end());
  }
  if (stems.empty()) {
    *error = "no annotations found under " + ann_dir.string();
    return false;
  }
  for (const auto& stem : stems) {
    AnnotatedImage img;
    if (!read_pascal_annotation((ann_dir / (stem + ".txt")).string(), root, &img, error)) return false;
    if (img.image_path.empty()) {
      *error = "image of " + img.annotation_path + " not found under " + root;
      return false;
    }
    out->push_back(std::move(img));
  }
  return true;
}

}  // namespace ubd::eval
