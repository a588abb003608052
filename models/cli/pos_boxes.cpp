// `ubd-offline pos-boxes`: the person-box CSVs of the side and three-quarter view crops
// (VIPeR and the four PETA sets) for `train-detector --pos-boxes`, and the measurements
// their geometry rests on (models/trainer/POSITIVE_BOXES.md).
//   --measure DIR: per set, the per-crop person extent (models/common/person_extent.h) as
//     quartiles of fractions of the crop, a mean image with its foreground row profile, and
//     an overlay of 20 random side-view crops with the person box (green), its upper-body square (red)
//     and the per-crop measurement (blue).
//   --out-dir DIR: <set>_side.csv (E, W, SE, SW, NE, NW) and <set>_all.csv (every labelled
//     view), file names relative to the data folder.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/cli/command.h"
#include "engine/cli/option_reader.h"
#include "engine/cli/output_file.h"
#include "models/common/person_extent.h"
#include "models/trainer/image_folder.h"
#include "models/trainer/training_windows.h"

namespace {

constexpr const char* kUsage =
    "usage: ubd-offline pos-boxes --data DIR [--out-dir DIR] [--measure DIR]\n"
    "  --data DIR      shared/data (viper/, peta/, pose/)\n"
    "  --out-dir DIR   write <set>_side.csv and <set>_all.csv (file,x,y,w,h relative to DIR of --data)\n"
    "  --measure DIR   write per-set geometry measurements (stdout) and mean/overlay PNGs into DIR\n";

// Person box of a set's crops as fractions of the crop: head top and height of the crop
// height, centre of the crop width; width as a fraction of the person height (it only
// places the centre). Values from `--measure` (POSITIVE_BOXES.md).
struct SetGeometry {
  const char* name;    // file prefix in the pose CSV ("" for VIPeR)
  const char* folder;  // below --data
  double top, height, centre, width;
};
constexpr SetGeometry kSets[] = {
    {"viper", "viper", 0.025, 0.96, 0.5, 0.34}, {"TownCentre", "peta", 0.04, 0.93, 0.5, 0.36},
    {"GRID", "peta", 0.01, 0.97, 0.5, 0.27},    {"CUHK", "peta", 0.05, 0.90, 0.5, 0.29},
    {"3DPeS", "peta", 0.02, 0.94, 0.5, 0.23},
};

bool side_view(const std::string& l) {
  return l == "E" || l == "W" || l == "SE" || l == "SW" || l == "NE" || l == "NW";
}
bool labelled(const std::string& l) { return side_view(l) || l == "N" || l == "S"; }

struct Crop {
  std::string file;  // relative to --data
  std::string label;
};

// Crops of one set with their pose label, in the CSV's order.
bool read_set(const std::string& data, const SetGeometry& s, std::vector<Crop>* out, std::string* error) {
  const bool viper = std::string(s.folder) == "viper";
  const std::string csv = data + (viper ? "/pose/viper_pose.csv" : "/pose/peta_pose.csv");
  std::ifstream in(csv);
  if (!in) return *error = "cannot read " + csv, false;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string item;
    while (std::getline(ss, item, ',')) f.push_back(item);
    if (f.size() < 2) continue;
    const std::string label = f.back();
    if (!viper && f[0].rfind(std::string(s.name) + "/", 0) != 0) continue;
    out->push_back(Crop{std::string(s.folder) + "/" + f[0], label});
  }
  if (out->empty()) return *error = std::string("no crops of set ") + s.name + " in " + csv, false;
  return true;
}

ubd::Box person_box(const SetGeometry& s, int w, int h) {
  const double ph = s.height * h, pw = s.width * ph;
  return ubd::Box{static_cast<float>(s.centre * w - 0.5 * pw), static_cast<float>(s.top * h), static_cast<float>(pw),
                  static_cast<float>(ph)};
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * (v.size() - 1)))];
}

// On the set's mean image: per row, the CIELab distance between the central columns
// (0.4-0.6 of the width) and the outer ones (0-0.1, 0.9-1); the person spans the rows where
// it exceeds half its median over the torso rows (0.15-0.5 of the height).
struct MeanExtent {
  double top = 0, bottom = 0;  // fractions of the crop height
};
MeanExtent mean_image_extent(const cv::Mat& mean_bgr) {
  cv::Mat f, lab;
  mean_bgr.convertTo(f, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(f, lab, cv::COLOR_BGR2Lab);
  const int w = lab.cols, h = lab.rows;
  std::vector<double> contrast(static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y) {
    cv::Vec3d c(0, 0, 0), o(0, 0, 0);
    int nc = 0, no = 0;
    for (int x = 0; x < w; ++x) {
      const double u = (x + 0.5) / w;
      const cv::Vec3f p = lab.at<cv::Vec3f>(y, x);
      if (u >= 0.4 && u <= 0.6) c += cv::Vec3d(p[0], p[1], p[2]), ++nc;
      if (u <= 0.1 || u >= 0.9) o += cv::Vec3d(p[0], p[1], p[2]), ++no;
    }
    contrast[static_cast<std::size_t>(y)] = cv::norm(c / nc - o / no);
  }
  const std::vector<double> torso(contrast.begin() + h * 15 / 100, contrast.begin() + h / 2);
  const double half = 0.5 * quantile(torso, 0.5);
  MeanExtent e;
  int top = 0, bottom = h;
  while (top < h / 2 && contrast[static_cast<std::size_t>(top)] < half) ++top;
  while (bottom > h / 2 && contrast[static_cast<std::size_t>(bottom - 1)] < half) --bottom;
  e.top = static_cast<double>(top) / h, e.bottom = static_cast<double>(bottom) / h;
  return e;
}

void draw_box(cv::Mat* img, const ubd::Box& b, double scale, const cv::Scalar& colour) {
  cv::rectangle(*img, cv::Point2d(b.x * scale, b.y * scale), cv::Point2d((b.x + b.w) * scale, (b.y + b.h) * scale),
                colour, 1);
}

bool measure(const std::string& data, const SetGeometry& s, const std::vector<Crop>& crops, const std::string& dir,
             std::string* error) {
  constexpr int kMeanW = 64, kMeanH = 160, kOverlays = 20, kTileH = 256;
  std::vector<double> top, height, width, centre, aspect;
  cv::Mat sum(kMeanH, kMeanW, CV_64FC3, cv::Scalar::all(0));
  std::vector<double> profile_sum(kMeanH, 0.0);
  int n = 0;
  for (const Crop& c : crops) {
    cv::Mat img;
    if (!ubd::train::load_bgr(data + "/" + c.file, &img, error)) return false;
    cv::Mat small, small_f;
    cv::resize(img, small, cv::Size(kMeanW, kMeanH), 0, 0, cv::INTER_AREA);
    small.convertTo(small_f, CV_64FC3);
    sum += small_f;
    ++n;
    std::vector<double> prof;
    const ubd::common::PersonExtent e = ubd::common::measure_person_extent(small, &prof);
    for (int y = 0; y < kMeanH; ++y) profile_sum[static_cast<std::size_t>(y)] += prof.empty() ? 0 : prof[y];
    aspect.push_back(static_cast<double>(img.cols) / img.rows);
    if (!e.found) continue;
    top.push_back(e.top / kMeanH), height.push_back((e.bottom - e.top) / kMeanH);
    width.push_back((e.right - e.left) / kMeanW * aspect.back() / height.back());
    centre.push_back(0.5 * (e.left + e.right) / kMeanW);
  }
  auto q = [](const std::vector<double>& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.3f [%.3f %.3f]", quantile(v, 0.5), quantile(v, 0.25), quantile(v, 0.75));
    return std::string(buf);
  };
  std::printf("%-10s crops %4d measured %4zu  aspect w/h %s\n", s.name, n, top.size(), q(aspect).c_str());
  std::printf("  head top / crop h  %s\n  person h / crop h  %s\n  torso w / person h %s\n  centre / crop w    %s\n",
              q(top).c_str(), q(height).c_str(), q(width).c_str(), q(centre).c_str());
  // Mean image at 4x with the mean foreground profile beside it and the set's person box.
  cv::Mat mean;
  cv::Mat(sum / n).convertTo(mean, CV_8UC3);
  const MeanExtent me = mean_image_extent(mean);
  std::printf("  mean image: head top / crop h %.3f, feet / crop h %.3f, person h / crop h %.3f\n", me.top, me.bottom,
              me.bottom - me.top);
  cv::Mat big;
  cv::resize(mean, big, cv::Size(kMeanW * 4, kMeanH * 4), 0, 0, cv::INTER_NEAREST);
  cv::Mat panel(kMeanH * 4, kMeanW * 4 + 200, CV_8UC3, cv::Scalar::all(255));
  big.copyTo(panel(cv::Rect(0, 0, kMeanW * 4, kMeanH * 4)));
  for (int y = 0; y < kMeanH; ++y) {
    const int len = static_cast<int>(190 * profile_sum[static_cast<std::size_t>(y)] / n);
    cv::rectangle(panel, cv::Rect(kMeanW * 4 + 5, y * 4, std::max(1, len), 4), cv::Scalar(0, 0, 0), cv::FILLED);
  }
  const ubd::Box pm = person_box(s, kMeanW, kMeanH);
  draw_box(&panel, pm, 4, cv::Scalar(0, 200, 0));
  draw_box(&panel, ubd::train::upper_body_of_person(pm), 4, cv::Scalar(0, 0, 255));
  if (!cv::imwrite(dir + "/" + s.name + "_mean.png", panel)) return *error = "cannot write PNGs in " + dir, false;
  // Overlays of random crops, each scaled to kTileH rows.
  std::mt19937_64 rng(12);
  std::vector<const Crop*> sides;
  for (const Crop& c : crops)
    if (side_view(c.label)) sides.push_back(&c);
  std::vector<cv::Mat> tiles;
  for (int k = 0; k < kOverlays && !sides.empty(); ++k) {
    const Crop& c = *sides[static_cast<std::size_t>(rng() % sides.size())];
    cv::Mat img;
    if (!ubd::train::load_bgr(data + "/" + c.file, &img, error)) return false;
    const double sc = static_cast<double>(kTileH) / img.rows;
    cv::Mat t;
    cv::resize(img, t, cv::Size(static_cast<int>(std::lround(img.cols * sc)), kTileH), 0, 0, cv::INTER_LINEAR);
    cv::Mat tile(kTileH, 140, CV_8UC3, cv::Scalar::all(128));
    const int x0 = std::max(0, (140 - t.cols) / 2);
    t(cv::Rect(0, 0, std::min(t.cols, 140), kTileH)).copyTo(tile(cv::Rect(x0, 0, std::min(t.cols, 140), kTileH)));
    const ubd::Box p = person_box(s, img.cols, img.rows);
    auto shifted = [&](ubd::Box b) { return ubd::Box{b.x + static_cast<float>(x0 / sc), b.y, b.w, b.h}; };
    const ubd::common::PersonExtent e = ubd::common::measure_person_extent(img);
    if (e.found)
      draw_box(&tile,
               shifted(ubd::Box{static_cast<float>(e.left), static_cast<float>(e.top),
                                static_cast<float>(e.right - e.left), static_cast<float>(e.bottom - e.top)}),
               sc, cv::Scalar(255, 0, 0));
    draw_box(&tile, shifted(p), sc, cv::Scalar(0, 200, 0));
    draw_box(&tile, shifted(ubd::train::upper_body_of_person(p)), sc, cv::Scalar(0, 0, 255));
    cv::putText(tile, c.label, cv::Point(3, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 255, 255), 1);
    tiles.push_back(tile);
  }
  cv::Mat row1, row2;
  const std::size_t half = (tiles.size() + 1) / 2;
  cv::hconcat(std::vector<cv::Mat>(tiles.begin(), tiles.begin() + static_cast<std::ptrdiff_t>(half)), row1);
  std::vector<cv::Mat> rest(tiles.begin() + static_cast<std::ptrdiff_t>(half), tiles.end());
  while (rest.size() < half) rest.push_back(cv::Mat(kTileH, 140, CV_8UC3, cv::Scalar::all(255)));
  cv::hconcat(rest, row2);
  cv::Mat grid;
  cv::vconcat(row1, row2, grid);
  if (!cv::imwrite(dir + "/" + s.name + "_overlay.png", grid)) return *error = "cannot write PNGs in " + dir, false;
  return true;
}

bool write_csvs(const std::string& data, const SetGeometry& s, const std::vector<Crop>& crops, const std::string& dir,
                std::string* error) {
  std::ostringstream side, all;
  side << "file,x,y,w,h\n";
  all << "file,x,y,w,h\n";
  std::map<std::string, int> counts;
  int n_side = 0, n_all = 0;
  for (const Crop& c : crops) {
    if (!labelled(c.label)) continue;
    cv::Mat img;
    if (!ubd::train::load_bgr(data + "/" + c.file, &img, error)) return false;
    const ubd::Box p = person_box(s, img.cols, img.rows);
    char line[512];
    std::snprintf(line, sizeof line, "%s,%.2f,%.2f,%.2f,%.2f\n", c.file.c_str(), p.x, p.y, p.w, p.h);
    all << line, ++n_all;
    if (side_view(c.label)) side << line, ++n_side;
    ++counts[c.label];
  }
  if (!ubd::cli::write_file_atomically(dir + "/" + s.name + "_side.csv", side.str(), error) ||
      !ubd::cli::write_file_atomically(dir + "/" + s.name + "_all.csv", all.str(), error))
    return false;
  std::printf("%-10s side %4d all %4d :", s.name, n_side, n_all);
  for (const char* l : {"N", "NE", "E", "SE", "S", "SW", "W", "NW"}) std::printf(" %s %d", l, counts[l]);
  std::printf("\n");
  return true;
}

int run_pos_boxes(int argc, char** argv) {
  std::string data, out_dir, measure_dir;
  ubd::cli::OptionReader args("pos-boxes", argc, argv, kUsage);
  while (args.next()) {
    const std::string& a = args.option();
    if (a == "--help" || a == "-h") return std::printf("%s", kUsage), 0;
    if (a == "--data") data = args.value();
    else if (a == "--out-dir") out_dir = args.value();
    else if (a == "--measure") measure_dir = args.value();
    else return std::fprintf(stderr, "pos-boxes: unknown option %s\n%s", a.c_str(), kUsage), 2;
  }
  if (data.empty() || (out_dir.empty() && measure_dir.empty())) return std::fprintf(stderr, "%s", kUsage), 2;
  for (const SetGeometry& s : kSets) {
    std::vector<Crop> crops;
    std::string error;
    const bool ok = read_set(data, s, &crops, &error) &&
                    (measure_dir.empty() || measure(data, s, crops, measure_dir, &error)) &&
                    (out_dir.empty() || write_csvs(data, s, crops, out_dir, &error));
    if (!ok) return std::fprintf(stderr, "pos-boxes: %s\n", error.c_str()), 1;
  }
  return 0;
}

}  // namespace

static const int kPosBoxesRegistered = ubd::cli::register_command(
    "pos-boxes", "person-box CSVs of the side-view crops (VIPeR, PETA) for train-detector --pos-boxes", run_pos_boxes);
