// `ubd classify [--model POSE_BLOB] --boxes BOXES.csv [--json OUT.json]`: upper-body
// orientation of given boxes (e.g. from another detector or a tracker).
// BOXES.csv: header `image,x,y,w,h`, one upper-body box per row in the toolbox convention
// (0-based continuous pixels); image paths relative to the CSV's directory unless absolute.
// Output: one JSON record per row,
//   {"image":..,"x":..,"y":..,"w":..,"h":..,"label":"SW","scores":{"N":..,...}}
// written as a JSON array to --json (or stdout). A row whose box the engine rejects gets
// "error" instead of label/scores, and the command exits with status 1 at the end.
// OpenCV only decodes images here; all the work is the engine's.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <limits.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "engine/cli/command.h"
#include "engine/pose/pose_classifier.h"
#include "platform/arena.h"
#include "platform/file_map.h"

namespace ubd::cli {
namespace {

// bin/models/pose.ubm next to the executable (the build copies shipped blobs there).
std::string default_pose_model() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "models/pose.ubm";
  std::string exe(buf, static_cast<std::size_t>(n));
  return exe.substr(0, exe.rfind('/') + 1) + "models/pose.ubm";
}

std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      out += b;
    } else out += c;
  }
  return out;
}

struct BoxRow {
  std::string image;
  Box box;
};

bool read_boxes(const std::string& path, std::vector<BoxRow>* rows, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read " + path;
    return false;
  }
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "image,x,y,w,h") {
    *error = path + ": header must be image,x,y,w,h";
    return false;
  }
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cells[5];
    int k = 0;
    while (k < 5 && std::getline(ss, cells[k], ',')) ++k;
    float v[4];
    bool ok = k == 5;
    for (int i = 0; ok && i < 4; ++i) {
      char* end = nullptr;
      v[i] = std::strtof(cells[i + 1].c_str(), &end);
      ok = end != cells[i + 1].c_str() && *end == '\0';
    }
    if (!ok) {
      *error = path + ":" + std::to_string(number) + ": expected image,x,y,w,h with numbers";
      return false;
    }
    BoxRow r;
    r.image = (!cells[0].empty() && cells[0][0] == '/') ? cells[0] : dir + cells[0];
    r.box = Box{v[0], v[1], v[2], v[3]};
    rows->push_back(r);
  }
  return true;
}

int run_classify(int argc, char** argv) {
  std::string model_path = default_pose_model(), boxes_path, json_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--model" || a == "--boxes" || a == "--json") && i + 1 < argc) {
      (a == "--model" ? model_path : a == "--boxes" ? boxes_path : json_path) = argv[++i];
    } else if (a == "--help" || a == "-h") {
      std::printf("usage: ubd classify [--model POSE_BLOB] --boxes BOXES.csv [--json OUT.json]\n"
                  "  BOXES.csv: header image,x,y,w,h; one upper-body box per row (0-based pixels).\n"
                  "  Default model: %s\n", default_pose_model().c_str());
      return 0;
    } else {
      std::fprintf(stderr, "classify: unknown or incomplete option %s (see --help)\n", a.c_str());
      return 2;
    }
  }
  if (boxes_path.empty()) {
    std::fprintf(stderr, "classify: --boxes BOXES.csv is required\n");
    return 2;
  }
  MappedFile blob;
  if (!blob.open(model_path.c_str())) {
    std::fprintf(stderr, "classify: cannot open pose model %s: %s\n", model_path.c_str(), blob.error().c_str());
    return 1;
  }
  PoseModel model;
  if (model.open(blob.data(), blob.size()) != Status::kOk) {
    std::fprintf(stderr, "classify: %s: %s\n", model_path.c_str(), model.error());
    return 1;
  }
  std::vector<std::uint8_t> arena_buf(PoseClassifier::arena_bytes(model));
  Arena arena(arena_buf.data(), arena_buf.size());
  PoseClassifier classifier;
  Status s = classifier.init(model, arena);
  if (s != Status::kOk) {
    std::fprintf(stderr, "classify: %s\n", status_message(s));
    return 1;
  }
  std::vector<BoxRow> rows;
  std::string error;
  if (!read_boxes(boxes_path, &rows, &error)) {
    std::fprintf(stderr, "classify: %s\n", error.c_str());
    return 1;
  }

  std::ostringstream json;
  json << "[\n";
  std::string loaded_path;
  cv::Mat img;
  int failures = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const BoxRow& r = rows[i];
    if (r.image != loaded_path) {  // consecutive rows of one image decode it once
      img = cv::imread(r.image, cv::IMREAD_COLOR);
      loaded_path = r.image;
    }
    char head[512];
    std::snprintf(head, sizeof head, "  {\"image\": \"%s\", \"x\": %.2f, \"y\": %.2f, \"w\": %.2f, \"h\": %.2f, ",
                  json_escape(r.image).c_str(), r.box.x, r.box.y, r.box.w, r.box.h);
    json << head;
    PoseResult res;
    if (img.empty()) {
      s = Status::kNullPointer;
      json << "\"error\": \"cannot decode image\"}";
    } else {
      const ImageView view{img.data, img.cols, img.rows, static_cast<std::ptrdiff_t>(img.step[0]), PixelFormat::kBgr8};
      s = classifier.classify(view, r.box, &res);
      if (s != Status::kOk) {
        json << "\"error\": \"" << status_message(s) << "\"}";
      } else {
        json << "\"label\": \"" << pose_class_name(res.label) << "\", \"scores\": {";
        for (int k = 0; k < kPoseClassCount; ++k) {
          char b[48];
          std::snprintf(b, sizeof b, "%s\"%s\": %.4f", k ? ", " : "", pose_class_name(k), res.scores[k]);
          json << b;
        }
        json << "}}";
      }
    }
    if (s != Status::kOk) {
      ++failures;
      std::fprintf(stderr, "classify: %s row %zu: %s\n", r.image.c_str(), i + 2, status_message(s));
    }
    json << (i + 1 < rows.size() ? ",\n" : "\n");
  }
  json << "]\n";
  if (json_path.empty()) {
    std::fputs(json.str().c_str(), stdout);
  } else {
    std::ofstream out(json_path);
    out << json.str();
    if (!out) {
      std::fprintf(stderr, "classify: cannot write %s\n", json_path.c_str());
      return 1;
    }
  }
  return failures ? 1 : 0;
}

}  // namespace

UBD_COMMAND(classify, "upper-body orientation (8 classes) of boxes listed in a CSV", run_classify);

}  // namespace ubd::cli
