#include "models/pose/pose_samples.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/upper_body.h"
#include "engine/pose/crop_resize.h"
#include "engine/pose/pose_class.h"

namespace ubd::pose {
namespace {

// Geometry of the fixed-size crops of each source (see the header).
constexpr float kInriaCx = 48.0f, kInriaTop = 32.0f, kInriaHeight = 96.0f;
constexpr float kMitCx = 32.0f, kMitTop = 15.0f, kMitHeight = 98.0f;
constexpr float kViperCx = 24.0f, kViperTop = 3.5f, kViperHeight = 124.0f;

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    cells.push_back(cell);
  }
  return cells;
}

// Reads a CSV with a header line; calls row(cells, line_number) for every data line.
template <typename RowFn>
bool read_csv(const std::string& path, std::size_t min_cells, RowFn row, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read " + path;
    return false;
  }
  std::string line;
  std::getline(in, line);  // header
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = split_csv(line);
    if (cells.size() < min_cells) {
      *error = path + ":" + std::to_string(number) + ": expected " + std::to_string(min_cells) + " fields";
      return false;
    }
    if (!row(cells, number)) {
      *error = path + ":" + std::to_string(number) + ": bad row '" + line + "'";
      return false;
    }
  }
  return true;
}

// Fixed-geometry crops listed as file,label (INRIA, MIT) or file,angle,label (VIPeR).
bool read_fixed_crops(const std::string& csv, const std::string& image_dir, std::size_t label_column, PoseSource source,
                      Box box, int first_group, std::vector<PoseSample>* out, std::string* error) {
  int group = first_group;
  return read_csv(
      csv, label_column + 1,
      [&](const std::vector<std::string>& cells, int) {
        const int label = parse_pose_class(cells[label_column].c_str());
        if (label < 0) return cells[label_column] == "?" || cells[label_column] == "x";
        PoseSample s;
        s.image = image_dir + "/" + cells[0];
        if (!std::ifstream(s.image)) {
          *error = csv + ": crop " + s.image + " is missing";
          return false;
        }
        s.box = box;
        s.label = label;
        s.source = source;
        s.group = group++;
        out->push_back(s);
        return true;
      },
      error);
}

}  // namespace

const char* pose_source_name(PoseSource s) {
  switch (s) {
    case PoseSource::kInria: return "inria";
    case PoseSource::kViper: return "viper";
    case PoseSource::kMit: return "mit";
    case PoseSource::kPennFudan: return "pennfudan";
    case PoseSource::kTud: return "tud";
    case PoseSource::kTownCentre: return "towncentre";
    case PoseSource::kGrid: return "grid";
    case PoseSource::kCuhk: return "cuhk";
    case PoseSource::k3dpes: return "3dpes";
  }
  return "?";
}

Box upper_body_square(float cx, float top, float person_height) {
  const float side = kUpperBodySidePerHeight * person_height;
  return Box{cx - side / 2, top, side, side};
}

bool read_inria_pose(const std::string& root, int first_group, std::vector<PoseSample>* out, std::string* error) {
  return read_fixed_crops(root + "/pose/inria_pose.csv", root + "/inria_pos", 1, PoseSource::kInria,
                          upper_body_square(kInriaCx, kInriaTop, kInriaHeight), first_group, out, error);
}

bool read_mit_pose(const std::string& root, int first_group, std::vector<PoseSample>* out, std::string* error) {
  return read_fixed_crops(root + "/pose/mit_pose.csv", root + "/mit_pos", 1, PoseSource::kMit,
                          upper_body_square(kMitCx, kMitTop, kMitHeight), first_group, out, error);
}

bool read_viper_pose(const std::string& root, int first_group, std::vector<PoseSample>* out, std::string* error) {
  const Box box = upper_body_square(kViperCx, kViperTop, kViperHeight);
  return read_csv(
      root + "/pose/viper_pose.csv", 3,
      [&](const std::vector<std::string>& cells, int) {
        const int label = parse_pose_class(cells[2].c_str());
        if (label < 0) return cells[2] == "?" || cells[2] == "x";
        // cam_{a,b}_<id>_<angle>.png: the person id ties the two camera views together.
        const std::string& f = cells[0];
        if (f.size() < 8 || f.compare(0, 4, "cam_") != 0) return false;
        const std::size_t id_start = 6, id_end = f.find('_', id_start);
        if (id_end == std::string::npos) return false;
        char* end = nullptr;
        const long id = std::strtol(f.c_str() + id_start, &end, 10);
        if (end != f.c_str() + id_end || id < 0) return false;
        PoseSample s;
        s.image = root + "/viper/" + f;
        s.box = box;
        s.label = label;
        s.source = PoseSource::kViper;
        s.group = first_group + static_cast<int>(id);
        out->push_back(s);
        return true;
      },
      error);
}

namespace {

struct PetaSet {
  const char* dir;
  PoseSource source;
  float top, height;  // head top and person height as fractions of the crop height (header)
  bool grouped;       // leading <id>_ of the file name is the person
};
constexpr PetaSet kPetaSets[] = {
    {"TownCentre", PoseSource::kTownCentre, 0.055f, 0.92f, true},
    {"CUHK", PoseSource::kCuhk, 0.055f, 0.91f, false},
    {"GRID", PoseSource::kGrid, 0.015f, 0.955f, true},
    {"3DPeS", PoseSource::k3dpes, 0.015f, 0.965f, true},
};

}  // namespace

bool read_peta_pose(const std::string& root, int first_group, std::vector<PoseSample>* out, std::string* error) {
  const std::string csv = root + "/pose/peta_pose.csv";
  std::map<std::string, int> person_group;  // "<set>/<id>" -> group
  int next_group = first_group;
  std::vector<PoseSample> read;
  std::string row_error;
  const bool ok = read_csv(
      csv, 2,
      [&](const std::vector<std::string>& cells, int line) {
        const std::string where = csv + ":" + std::to_string(line) + ": ";
        const std::string& f = cells[0];
        const int label = parse_pose_class(cells[1].c_str());
        if (label < 0 && cells[1] != "?" && cells[1] != "x") {
          row_error = where + "unknown class '" + cells[1] + "' (N NE E SE S SW W NW, ? or x)";
          return false;
        }
        const std::size_t slash = f.find('/');
        const PetaSet* set = nullptr;
        for (const PetaSet& p : kPetaSets)
          if (slash != std::string::npos && f.compare(0, slash, p.dir) == 0) set = &p;
        if (set == nullptr) {
          row_error = where + "'" + f + "' is in none of the sets TownCentre/, CUHK/, GRID/, 3DPeS/";
          return false;
        }
        if (label < 0) return true;
        const std::string path = root + "/peta/" + f;
        const cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
        if (img.empty()) {
          row_error = where + "crop " + path + " is missing or cannot be decoded";
          return false;
        }
        PoseSample s;
        s.image = path;
        s.box = upper_body_square(img.cols / 2.0f, set->top * img.rows, set->height * img.rows);
        if (s.box.w < kMinPoseBoxSide) {
          row_error = where + "crop " + f + " (" + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                      ") gives an upper-body square of " + std::to_string(s.box.w) + " px, below the " +
                      std::to_string(static_cast<int>(kMinPoseBoxSide)) + " px minimum";
          return false;
        }
        s.label = label;
        s.source = set->source;
        s.image_w = img.cols;
        s.image_h = img.rows;
        const std::string name = f.substr(slash + 1);
        const std::string person = set->grouped ? name.substr(0, name.find('_')) : name;
        const std::string key = std::string(set->dir) + "/" + person;
        auto it = person_group.find(key);
        if (it == person_group.end()) it = person_group.emplace(key, next_group++).first;
        s.group = it->second;
        read.push_back(s);
        return true;
      },
      error);
  if (!ok) {
    if (!row_error.empty()) *error = row_error;
    return false;
  }
  out->insert(out->end(), read.begin(), read.end());
  return true;
}

bool read_pennfudan_dev_pose(const std::string& root, int first_group, std::vector<PoseSample>* out,
                             std::string* error) {
  int group = first_group;
  return read_csv(
      root + "/pose/pennfudan_dev_pose.csv", 7,
      [&](const std::vector<std::string>& cells, int) {
        const int label = parse_pose_class(cells[6].c_str());
        if (label < 0) return cells[6] == "?" || cells[6] == "x";
        const float x0 = std::strtof(cells[2].c_str(), nullptr), y0 = std::strtof(cells[3].c_str(), nullptr);
        const float x1 = std::strtof(cells[4].c_str(), nullptr), y1 = std::strtof(cells[5].c_str(), nullptr);
        if (!(x1 >= x0 && y1 >= y0)) return false;
        PoseSample s;
        s.image = root + "/pennfudan/PNGImages/" + cells[0];
        // 1-based inclusive pixels -> continuous 0-based coordinates (data/README).
        s.box = upper_body_square((x0 + x1) / 2 - 0.5f, y0 - 1, y1 - y0 + 1);
        s.label = label;
        s.source = PoseSource::kPennFudan;
        s.group = group++;
        out->push_back(s);
        return true;
      },
      error);
}

void add_mirrors(std::vector<PoseSample>* samples) {
  const std::size_t n = samples->size();
  samples->reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    PoseSample m = (*samples)[i];
    m.mirrored = !m.mirrored;
    m.label = mirrored_pose_class(m.label);
    samples->push_back(m);
  }
}

int max_group(const std::vector<PoseSample>& samples) {
  int g = -1;
  for (const auto& s : samples) g = std::max(g, s.group);
  return g;
}

}  // namespace ubd::pose
