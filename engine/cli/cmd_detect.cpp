// `ubd detect [--model BLOB] [--json OUT.json] [--out DIR] [--isa NAME] [--arith MODE] [--max-frames N] INPUT...`
// Detects upper bodies (or whatever the model was trained on) in image files, directories of
// images, video files or cameras (camera:N). Single-threaded. OpenCV decodes and draws only.
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "engine/cli/command.h"
#include "engine/cli/detection_annotation.h"
#include "engine/cli/detection_drawing.h"
#include "engine/cli/detection_json.h"
#include "engine/cli/detector_session.h"
#include "engine/cli/frame_source.h"
#include "engine/cli/model_locator.h"
#include "engine/detect/detector_model.h"
#include "models/common/progress.h"
#include "platform/file_map.h"
#include "simd/arithmetic.h"
#include "simd/isa.h"

namespace ubd::cli {
namespace {

constexpr const char* kUsage =
    "usage: ubd detect [--model BLOB] [--json OUT.json] [--out DIR] [--isa NAME] [--arith MODE] [--max-frames N]\n"
    "                  INPUT...\n"
    "  INPUT      an image file, a directory of images, a video file, or camera:N\n"
    "  --model    detector blob (.ubm); default: <exe dir>/models/default.ubm, else the first detector blob there\n"
    "  --json     write one JSON record per frame (boxes in the toolbox's 0-based pixel convention)\n"
    "  --out      write annotated images (same name) / videos (<name>.avi) into DIR\n"
    "  --isa      force an instruction set: scalar, sse41, avx2, avx512, neon (default: best available)\n"
    "  --arith    channel arithmetic: reference (the toolbox's rcp/rsqrt, default) or portable (correctly\n"
    "             rounded division and sqrt: the same detections on every CPU and ISA, no tables)\n"
    "  --max-frames  stop each video/camera input after N frames\n"
    "  --pose-model  pose blob for each person's orientation (default <exe dir>/models/pose.ubm)\n"
    "  --no-pose  skip the pose classifier\n"
    "Without --json and --out, detections are printed to stdout.\n";

struct Options {
  std::string model;
  std::string json;
  std::string out_dir;
  std::string isa;
  std::string arith;
  long max_frames = 0;
  std::vector<std::string> inputs;
  std::string pose_model;  // "" = the shipped default next to the executable
  bool pose = true;
};

// Parses argv; returns -1 to go on, else the exit code.
int parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* dst) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "ubd detect: %s needs a value\n", a.c_str());
        return false;
      }
      *dst = argv[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--model") {
      if (!value(&o->model)) return 2;
    } else if (a == "--json") {
      if (!value(&o->json)) return 2;
    } else if (a == "--out") {
      if (!value(&o->out_dir)) return 2;
    } else if (a == "--isa") {
      if (!value(&o->isa)) return 2;
    } else if (a == "--arith") {
      if (!value(&o->arith)) return 2;
    } else if (a == "--pose-model") {
      if (!value(&o->pose_model)) return 2;
    } else if (a == "--no-pose") {
      o->pose = false;
    } else if (a == "--max-frames") {
      std::string n;
      if (!value(&n)) return 2;
      o->max_frames = std::strtol(n.c_str(), nullptr, 10);
      if (o->max_frames <= 0) {
        std::fprintf(stderr, "ubd detect: --max-frames needs a positive number\n");
        return 2;
      }
    } else if (a.size() > 1 && a[0] == '-' && a[1] == '-') {
      std::fprintf(stderr, "ubd detect: unknown option %s\n%s", a.c_str(), kUsage);
      return 2;
    } else {
      o->inputs.push_back(a);
    }
  }
  if (o->inputs.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  return -1;
}

bool make_directories(const std::string& path, std::string* error) {
  for (std::size_t i = 1; i <= path.size(); ++i) {
    if (i < path.size() && path[i] != '/') continue;
    const std::string prefix = path.substr(0, i);
    if (mkdir(prefix.c_str(), 0755) != 0 && errno != EEXIST) {
      *error = "cannot create directory " + prefix + ": " + std::strerror(errno);
      return false;
    }
  }
  return true;
}

std::string base_name(const std::string& path) {
  std::string p = path;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  const std::size_t slash = p.find_last_of('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

std::string stem(const std::string& name) {
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

}  // namespace

// Pose orientation per detection (engine/cli/cmd_classify.cpp).
std::unique_ptr<DetectionAnnotator> make_pose_annotator(const std::string& path, std::string* error);

namespace {

// The annotation seam: detection-describing steps (e.g. pose) are created here.
std::vector<std::unique_ptr<DetectionAnnotator>> make_annotators(const Options& options) {
  std::vector<std::unique_ptr<DetectionAnnotator>> out;
  if (!options.pose) return out;
  std::string error;
  if (auto pose = make_pose_annotator(options.pose_model, &error)) out.push_back(std::move(pose));
  else std::fprintf(stderr, "ubd detect: no pose classification: %s\n", error.c_str());
  return out;
}

class DetectRun {
 public:
  DetectRun(const Options& o, const DetectorModel& model,
            std::vector<std::unique_ptr<DetectionAnnotator>> annotators)
      : options_(o), session_(model), annotators_(std::move(annotators)) {
    for (const auto& a : annotators_) annotator_views_.push_back(a.get());
  }
  bool open_outputs();
  // Processes one input; false when it could not be read at all.
  bool run_input(const std::string& input);
  bool finish();

 private:
  bool process(const Frame& frame, const FrameSource& source, bool print);
  void write_annotated(const Frame& frame, const FrameSource& source, const std::vector<AnnotatedDetection>& dets);

  const Options& options_;
  DetectorSession session_;
  std::vector<std::unique_ptr<DetectionAnnotator>> annotators_;
  std::vector<const DetectionAnnotator*> annotator_views_;
  DetectionJsonWriter json_;
  cv::VideoWriter video_;
  std::string error_;
  int failed_frames_ = 0;
};

bool DetectRun::open_outputs() {
  // The JSON file's folder is created like --out's, so `--json out/a.json --out out` works
  // on a fresh checkout.
  const std::size_t slash = options_.json.find_last_of('/');
  const std::string json_dir = slash == std::string::npos ? std::string() : options_.json.substr(0, slash);
  const bool ok = (json_dir.empty() || make_directories(json_dir, &error_)) &&
                  (options_.json.empty() || json_.open(options_.json, &error_)) &&
                  (options_.out_dir.empty() || make_directories(options_.out_dir, &error_));
  if (!ok) std::fprintf(stderr, "ubd detect: %s\n", error_.c_str());
  return ok;
}

bool DetectRun::process(const Frame& frame, const FrameSource& source, bool print) {
  const cv::Mat& bgr = frame.bgr;
  ImageView view{bgr.data, bgr.cols, bgr.rows, static_cast<std::ptrdiff_t>(bgr.step[0]), PixelFormat::kBgr8};
  Detections found;
  double ms = 0;
  const Status s = session_.detect(view, &found, &ms);
  // A frame smaller than the model has no window: an empty record, not a failure.
  if (s == Status::kFrameTooSmall) found.count = 0;
  if (s != Status::kOk && s != Status::kFrameTooSmall) {
    std::fprintf(stderr, "ubd detect: %s (%dx%d): %s\n", frame.name.c_str(), bgr.cols, bgr.rows, status_message(s));
    ++failed_frames_;
    return false;
  }
  std::vector<AnnotatedDetection> dets(static_cast<std::size_t>(found.count));
  for (int i = 0; i < found.count; ++i) dets[static_cast<std::size_t>(i)].detection = found.items[i];
  for (const auto& a : annotators_) {
    if (!a->annotate(view, bgr, &dets, &error_))
      std::fprintf(stderr, "ubd detect: %s: %s\n", frame.name.c_str(), error_.c_str());
  }
  json_.write_frame(frame.name, frame.from_stream, bgr.cols, bgr.rows, ms, dets);
  if (!options_.out_dir.empty()) write_annotated(frame, source, dets);
  if (print) {
    std::printf("%s: %dx%d, %d detections, %.2f ms\n", frame.name.c_str(), bgr.cols, bgr.rows, found.count, ms);
    for (const AnnotatedDetection& d : dets)
      std::printf("  x %.1f y %.1f w %.1f h %.1f score %.2f%s%s\n", d.detection.box.x, d.detection.box.y,
                  d.detection.box.w, d.detection.box.h, d.detection.score, d.label.empty() ? "" : " ", d.label.c_str());
  }
  return true;
}

void DetectRun::write_annotated(const Frame& frame, const FrameSource& source,
                                const std::vector<AnnotatedDetection>& dets) {
  cv::Mat canvas = frame.bgr.clone();
  draw_detections(canvas, dets, annotator_views_);
  if (!frame.from_stream) {
    const std::string path = options_.out_dir + "/" + base_name(frame.name);
    if (!cv::imwrite(path, canvas)) std::fprintf(stderr, "ubd detect: cannot write %s\n", path.c_str());
    return;
  }
  if (!video_.isOpened()) {
    const std::string name = source.kind() == SourceKind::kCamera ? "camera" + source.input().substr(7)
                                                                  : stem(base_name(source.input()));
    const std::string path = options_.out_dir + "/" + name + ".avi";
    const double fps = source.fps() > 0 ? source.fps() : 25.0;
    if (!video_.open(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, canvas.size()))
      std::fprintf(stderr, "ubd detect: cannot write video %s\n", path.c_str());
  }
  if (video_.isOpened()) video_.write(canvas);
}

bool DetectRun::run_input(const std::string& input) {
  FrameSource source;
  if (!source.open(input, &error_)) {
    std::fprintf(stderr, "ubd detect: %s\n", error_.c_str());
    return false;
  }
  const bool quiet = !options_.json.empty() || !options_.out_dir.empty();
  const bool many = source.kind() == SourceKind::kDirectory || source.kind() == SourceKind::kVideo;
  std::unique_ptr<Progress> progress;
  if (quiet && many) {
    std::size_t total = source.expected_frames();
    if (options_.max_frames > 0 && source.kind() == SourceKind::kVideo)
      total = std::min<std::size_t>(total, static_cast<std::size_t>(options_.max_frames));
    progress = std::make_unique<Progress>(base_name(input), total);
  }
  const bool stream = source.kind() == SourceKind::kVideo || source.kind() == SourceKind::kCamera;
  Frame frame;
  long frames = 0;
  for (;;) {
    if (stream && options_.max_frames > 0 && frames >= options_.max_frames) break;
    const FrameSource::Next next = source.next(&frame);
    if (next == FrameSource::Next::kEnd) break;
    if (next == FrameSource::Next::kUnreadable) {
      std::fprintf(stderr, "%subd detect: %s\n", progress ? "\n" : "", source.error().c_str());
      ++failed_frames_;
    } else {
      process(frame, source, !quiet);
      ++frames;
    }
    if (progress) progress->tick();
  }
  if (progress) progress->done();
  if (video_.isOpened()) video_.release();
  return true;
}

bool DetectRun::finish() {
  if (!json_.close(&error_)) {
    std::fprintf(stderr, "ubd detect: %s\n", error_.c_str());
    return false;
  }
  return failed_frames_ == 0;
}

int run_detect(int argc, char** argv) {
  Options options;
  const int parsed = parse(argc, argv, &options);
  if (parsed >= 0) return parsed;

  if (!options.isa.empty()) {
    Isa isa;
    if (!parse_isa(options.isa.c_str(), &isa)) {
      std::fprintf(stderr, "ubd detect: unknown ISA '%s' (scalar, sse41, avx2, avx512, neon)\n", options.isa.c_str());
      return 2;
    }
    if (!force_isa(isa)) {
      std::fprintf(stderr, "ubd detect: ISA '%s' is not available on this machine/build\n", options.isa.c_str());
      return 2;
    }
  }
  Arithmetic arithmetic = Arithmetic::kReference;
  if (!options.arith.empty() && !parse_arithmetic(options.arith.c_str(), &arithmetic)) {
    std::fprintf(stderr, "ubd detect: unknown arithmetic '%s' (reference, portable)\n", options.arith.c_str());
    return 2;
  }
  std::string error;
  if (options.model.empty()) {
    options.model = default_model_path(&error);
    if (options.model.empty()) {
      std::fprintf(stderr, "ubd detect: %s\n", error.c_str());
      return 1;
    }
  }
  MappedFile blob;
  if (!blob.open(options.model.c_str())) {
    std::fprintf(stderr, "ubd detect: cannot read model %s: %s\n", options.model.c_str(), blob.error().c_str());
    return 1;
  }
  DetectorModel model;
  if (model.open(blob.data(), blob.size()) != Status::kOk) {
    std::fprintf(stderr, "ubd detect: bad model blob %s: %s\n", options.model.c_str(), model.error());
    return 1;
  }
  model.set_arithmetic(arithmetic);

  DetectRun run(options, model, make_annotators(options));
  if (!run.open_outputs()) return 1;
  bool all_read = true;
  for (const std::string& input : options.inputs) all_read = run.run_input(input) && all_read;
  const bool clean = run.finish();
  return all_read && clean ? 0 : 1;
}

}  // namespace
}  // namespace ubd::cli

UBD_COMMAND(detect, "detect people in images, directories, videos or camera:N", ubd::cli::run_detect);
