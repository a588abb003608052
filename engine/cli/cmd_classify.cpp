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

#include <cmath>
#include <memory>
#include <new>

#if UBD_CLI_OPENCV
#include <opencv2/imgproc.hpp>
#endif

#include "engine/cli/box_csv.h"
#include "engine/cli/command.h"
#include "engine/cli/detection_annotation.h"
#include "engine/cli/detection_json.h"
#include "engine/cli/frame_image.h"
#include "engine/cli/output_file.h"
#include "engine/cli/model_locator.h"
#include "engine/pose/pose_classifier.h"
#include "platform/arena.h"
#include "platform/file_map.h"

namespace ubd::cli {
namespace {

// <exe dir>/models/pose.ubm (the build copies models/shipped/ there, like the detector's blob).
std::string default_pose_model() {
  const std::string dir = executable_dir();
  return (dir.empty() ? std::string(".") : dir) + "/models/pose.ubm";
}

// A loaded pose model with its classifier and arena (one per command run).
struct PoseEngine {
  MappedFile blob;
  PoseModel model;
  std::vector<std::uint8_t> arena_buf;
  Arena arena;
  PoseClassifier classifier;

  bool load(const std::string& path, std::string* error) {
    if (!blob.open(path.c_str())) {
      *error = "cannot open pose model " + path + ": " + blob.error();
      return false;
    }
    if (model.open(blob.data(), blob.size()) != Status::kOk) {
      *error = path + ": " + model.error();
      return false;
    }
    const std::size_t bytes = PoseClassifier::arena_bytes(model);
    try {
      arena_buf.assign(bytes, 0);
    } catch (const std::bad_alloc&) {
      *error = "out of memory: the pose classifier needs " + std::to_string(bytes >> 20) + " MB";
      return false;
    }
    arena = Arena(arena_buf.data(), arena_buf.size());
    const Status s = classifier.init(model, arena);
    if (s != Status::kOk) {
      *error = std::string("pose classifier: ") + status_message(s);
      return false;
    }
    return true;
  }
};

std::string scores_json(const PoseResult& r) {
  std::string out = "{";
  for (int k = 0; k < kPoseClassCount; ++k) {
    char b[48];
    std::snprintf(b, sizeof b, "%s\"%s\": %.4f", k ? ", " : "", pose_class_name(k), r.scores[k]);
    out += b;
  }
  return out + "}";
}

// `ubd detect`'s pose step: classifies every detection's upper body, adds
// "pose": {"label": .., "scores": {..}} to its JSON and draws the orientation as an arrow
// seen from above: S (chest to the camera) points down, N up, E right, W left.
class PoseAnnotator : public DetectionAnnotator {
 public:
  bool load(const std::string& path, std::string* error) { return engine_.load(path, error); }

  bool annotate(const ImageView& frame, const FrameImage&, std::vector<AnnotatedDetection>* dets,
                std::string*) override {
    labels_.clear();
    boxes_.clear();
    for (AnnotatedDetection& d : *dets) {
      PoseResult r;
      if (engine_.classifier.classify(frame, upper_body(d.detection.box), &r) != Status::kOk) continue;
      if (!d.json_fields.empty()) d.json_fields += ", ";
      d.json_fields += std::string("\"pose\": {\"label\": \"") + pose_class_name(r.label) + "\", \"scores\": " +
                       scores_json(r) + "}";
      d.label += d.label.empty() ? pose_class_name(r.label) : std::string(" ") + pose_class_name(r.label);
      // Remembered for draw(), which only gets the detection back.
      labels_.push_back(static_cast<int>(r.label));
      boxes_.push_back(d.detection.box);
    }
    return true;
  }

  void draw(FrameImage& canvas, const AnnotatedDetection& det) const override {
#if UBD_CLI_OPENCV
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
      const Box& b = boxes_[i];
      if (b.x != det.detection.box.x || b.y != det.detection.box.y || b.w != det.detection.box.w) continue;
      // Compass angle of class k: N = up, clockwise in 45-degree steps.
      const double angle = labels_[i] * 3.14159265358979 / 4;
      const Box ub = upper_body(b);
      const cv::Point2d c(ub.x + ub.w / 2, ub.y + ub.h / 2);
      const double len = 0.45 * ub.w;
      const cv::Point2d tip(c.x + len * std::sin(angle), c.y - len * std::cos(angle));
      cv::arrowedLine(canvas, c, tip, cv::Scalar(0, 200, 255), std::max(2, static_cast<int>(ub.w / 25)), cv::LINE_AA,
                      0, 0.3);
    }
#else
    (void)canvas;
    (void)det;
#endif
  }

  // The upper-body square of a detection: a pedestrian-shaped box (taller than 1.5 x its
  // width, e.g. AcfInria's 0.41 aspect) gives its top w x w square (DESIGN.md section 6);
  // a square-ish box is the upper body already.
  static Box upper_body(const Box& b) { return b.h > 1.5f * b.w ? Box{b.x, b.y, b.w, b.w} : b; }

 private:
  PoseEngine engine_;
  mutable std::vector<int> labels_;
  mutable std::vector<Box> boxes_;
};

// One line from an exception's text.
std::string one_line(const char* what) {
  std::string s = what;
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

// Exit status: 0 every row classified, 1 some rows failed (each has an "error" record),
// 2 nothing could run (usage, model, CSV, output).
int run_classify_checked(int argc, char** argv) {
  std::string model_path = default_pose_model(), boxes_path, json_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--model" || a == "--boxes" || a == "--json") && i + 1 < argc) {
      (a == "--model" ? model_path : a == "--boxes" ? boxes_path : json_path) = argv[++i];
    } else if (a == "--help" || a == "-h") {
      std::printf("usage: ubd classify [--model POSE_BLOB] --boxes BOXES.csv [--json OUT.json]\n"
                  "  BOXES.csv: header image,x,y,w,h; one upper-body box per row (0-based pixels).\n"
                  "  Default model: %s\n"
                  "  A row that fails (image unreadable, box rejected) gets an \"error\" record and a line on\n"
                  "  stderr; the others go on. --json is written to a temporary file and renamed when done.\n"
                  "  Exit status: 0 all rows classified, 1 some rows failed, 2 nothing could run.\n",
                  default_pose_model().c_str());
      return 0;
    } else {
      std::fprintf(stderr, "ubd classify: unknown or incomplete option %s (see --help)\n", a.c_str());
      return 2;
    }
  }
  if (boxes_path.empty()) {
    std::fprintf(stderr, "ubd classify: --boxes BOXES.csv is required\n");
    return 2;
  }
  if (!json_path.empty() && (same_file(json_path, boxes_path) || same_file(json_path, model_path))) {
    std::fprintf(stderr, "ubd classify: --json %s is an input; refusing to write over it\n", json_path.c_str());
    return 2;
  }
  std::string error;
  PoseEngine engine;
  if (!engine.load(model_path, &error)) {
    std::fprintf(stderr, "ubd classify: %s\n", error.c_str());
    return 2;
  }
  PoseClassifier& classifier = engine.classifier;
  Status s = Status::kOk;
  std::vector<BoxRow> rows;
  if (!read_boxes(boxes_path, &rows, &error)) {
    std::fprintf(stderr, "ubd classify: %s\n", error.c_str());
    return 2;
  }
  for (const BoxRow& r : rows)
    if (!json_path.empty() && same_file(json_path, r.image)) {
      std::fprintf(stderr, "ubd classify: --json %s is an input image; refusing to write over it\n", json_path.c_str());
      return 2;
    }

  std::ostringstream json;
  json << "[\n";
  std::string loaded_path, decode_error;
  FrameImage img;
  int failures = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const BoxRow& r = rows[i];
    if (r.image != loaded_path) {  // consecutive rows of one image decode it once
      img = FrameImage();
      decode_error.clear();
      if (!decode_image_file(r.image, &img, &decode_error)) img = FrameImage();
      loaded_path = r.image;
    }
    // Built as a string: a long image path must not be cut short.
    char numbers[256];  // four finite floats with %.2f: at most 4 * 43 characters and the keys
    std::snprintf(numbers, sizeof numbers, "\"x\": %.2f, \"y\": %.2f, \"w\": %.2f, \"h\": %.2f, ", r.box.x, r.box.y,
                  r.box.w, r.box.h);
    json << "  {\"image\": " << json_string(r.image) << ", " << numbers;
    PoseResult res;
    std::string why;
    if (img.empty()) {
      why = decode_error.empty() ? "cannot decode image" : decode_error;
    } else {
      s = classifier.classify(bgr_view(img), r.box, &res);
      if (s != Status::kOk) why = status_message(s);
    }
    if (!why.empty()) {
      json << "\"error\": " << json_string(why) << "}";
      ++failures;
      std::fprintf(stderr, "ubd classify: %s row %zu: %s\n", boxes_path.c_str(), i + 2, why.c_str());
    } else {
      json << "\"label\": \"" << pose_class_name(res.label) << "\", \"scores\": " << scores_json(res) << "}";
    }
    json << (i + 1 < rows.size() ? ",\n" : "\n");
  }
  json << "]\n";
  const std::string text = json.str();
  if (json_path.empty()) {
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
      std::fprintf(stderr, "ubd classify: cannot write the JSON to stdout\n");
      return 2;
    }
  } else if (!write_file_atomically(json_path, text, &error)) {
    std::fprintf(stderr, "ubd classify: %s\n", error.c_str());
    return 2;
  }
  return failures ? 1 : 0;
}

int run_classify(int argc, char** argv) {
  try {
    return run_classify_checked(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "ubd classify: out of memory\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ubd classify: %s\n", one_line(e.what()).c_str());
  }
  return 2;
}

}  // namespace

UBD_COMMAND(classify, "upper-body orientation (8 classes) of boxes listed in a CSV", run_classify);

// For `ubd detect`: the pose annotator with the model at `path` ("" = the shipped default).
// nullptr with *error when the model cannot be used.
std::unique_ptr<DetectionAnnotator> make_pose_annotator(const std::string& path, std::string* error) {
  auto a = std::make_unique<PoseAnnotator>();
  if (!a->load(path.empty() ? default_pose_model() : path, error)) return nullptr;
  return a;
}

}  // namespace ubd::cli
