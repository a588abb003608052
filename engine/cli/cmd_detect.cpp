// `ubd detect [--model BLOB] [--json OUT.json] [--out DIR] [--isa NAME] [--arith MODE] [--threads N]
//             [--max-frames N] INPUT...`
// Detects upper bodies (or whatever the model was trained on) in image files, directories of
// images, video files or cameras (camera:N). Single-threaded. OpenCV decodes and draws only.
#include <signal.h>
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <new>
#include <set>
#include <limits>
#include <string>
#include <vector>

#if UBD_CLI_OPENCV
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#endif

#include "engine/cli/command.h"
#include "engine/cli/detection_annotation.h"
#include "engine/cli/detection_drawing.h"
#include "engine/cli/pose_step.h"
#include "engine/cli/detection_json.h"
#include "engine/cli/detector_session.h"
#include "engine/cli/frame_source.h"
#include "engine/cli/number_text.h"
#include "engine/cli/option_reader.h"
#include "engine/cli/model_locator.h"
#include "engine/cli/output_file.h"
#include "engine/detect/detector_model.h"
#include "engine/cli/progress.h"
#include "engine/cli/riff_file.h"
#include "engine/cli/text_options.h"
#include "platform/file_map.h"
#include "platform/clock.h"
#include "simd/arithmetic.h"
#include "simd/isa.h"

namespace ubd::cli {
namespace {

constexpr const char* kUsage =
    "usage: ubd detect [--model BLOB] [--json OUT.json] [--out DIR] [--isa NAME] [--arith MODE] [--max-frames N]\n"
    "                  [--threads N] INPUT...\n"
    "  INPUT      an image file, a directory of images, a video file or a named pipe carrying one, or camera:N\n"
    "  --model    detector blob or detector bundle (.ubm); default: <exe dir>/models/" UBD_DEFAULT_MODEL_NAME
    ",\n"
    "             else the first detector blob there\n"
    "  --json     write one JSON record per frame to OUT.json ('-': stdout); boxes in the toolbox's\n"
    "             0-based pixel convention; with a bundle, x/y/w/h is the upper-body square, \"member\"\n"
    "             the member that found it and a mapped member's own box follows under its label,\n"
    "             e.g. \"full_body\"\n"
    "  --out      write annotated images (same name) / videos (<name>.avi) into DIR (an image's place\n"
    "             may be a named pipe, which gets the encoded image; a video's must be a file)\n"
    "  --isa      force an instruction set: scalar, sse41, avx2, avx512, neon (default: best available)\n"
    "  --arith    channel arithmetic: reference (the toolbox's rcp/rsqrt, default) or portable (correctly\n"
    "             rounded division and sqrt: the same detections on every CPU and ISA, no tables)\n"
    "  --threads N  detect each frame on N threads (default 1; at most 64): the same detections, in\n"
    "             the same order; the pyramid splits in two, the cascade scans N ways\n"
    "  --max-frames  stop each video/camera input after N frames\n"
    "  --every-frame  process every frame of a video or camera; by default they run in real time:\n"
    "             frames that went by while the detector was busy are dropped (counted on stderr,\n"
    "             with the frame rate achieved; JSON records keep the frames' own indices)\n"
    "  --min-score S  leave out detections scoring below S (default: keep every box that passes the\n"
    "             cascade; for ubd_default.ubm, 5 is where its upper-body member leaves 0.01 false\n"
    "             positives per person-free training image)\n"
    "  --pose-model  pose blob for each person's orientation (default <exe dir>/models/pose.ubm)\n"
    "  --no-pose  skip the pose classifier\n"
    "Without --json and --out, detections are printed to stdout.\n"
    "Outputs are complete or absent: each is written to a temporary file beside it and renamed into\n"
    "place when done. --out never writes over an input; inputs of the same file name from different\n"
    "folders get NAME-2.EXT, NAME-3.EXT (the JSON record's \"annotated\" field names the file).\n"
    "A failed input or frame is reported on stderr (one line) and gets a JSON record with \"error\";\n"
    "an image whose annotated copy cannot be written keeps its detection record, with\n"
    "\"annotated_error\" in place of \"annotated\". The other inputs go on.\n"
    "SIGINT/SIGTERM: the current frame finishes, the JSON is closed (ending with\n"
    "{\"interrupted\": ..}) and an unfinished annotated video is removed.\n"
    "Exit status: 0 all inputs done, 1 some inputs or frames failed (or a video ended early),\n"
    "2 nothing could run (usage, model, outputs), 128+N interrupted by signal N.\n";

struct Options {
  std::string model;
  std::string json;
  std::string out_dir;
  std::string isa;
  std::string arith;
  long max_frames = 0;
  int threads = 1;
  // Detections scoring below this are left out of every output (the engine's own threshold is
  // the cascade's; its weakest boxes are mostly false positives).
  double min_score = -std::numeric_limits<double>::infinity();
  std::vector<std::string> inputs;
  std::string pose_model;  // "" = the shipped default next to the executable
  bool pose = true;
  // Videos and cameras are processed in real time: frames whose time has passed while the
  // detector was busy are dropped. true: every frame, however long it takes.
  bool every_frame = false;
};

// Parses argv; returns -1 to go on, else the exit code.
int parse(int argc, char** argv, Options* o) {
  const TextOption text_options[] = {{"--model", &o->model}, {"--json", &o->json},   {"--out", &o->out_dir},
                                     {"--isa", &o->isa},     {"--arith", &o->arith}, {"--pose-model", &o->pose_model}};
  OptionReader args("ubd detect", argc, argv);
  while (args.next()) {
    const std::string& a = args.option();
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (std::string* slot = text_option_slot(text_options, a)) {
      *slot = args.value();
    } else if (a == "--every-frame") {
      o->every_frame = true;
    } else if (a == "--no-pose") {
      o->pose = false;
    } else if (a == "--max-frames") {
      const std::string n = args.value();
      int frames = 0;
      // The whole value, in range: "5x" or an overflow is a mistake, not 5 or "unlimited".
      if (!parse_int(n, &frames, 1)) args.refuse("--max-frames needs a positive integer, got '" + n + "'");
      o->max_frames = frames;
    } else if (a == "--threads") {
      const std::string n = args.value();
      int t = 0;
      if (!parse_int(n, &t, 1, DetectorLimits::kMaxWorkers))
        args.refuse("--threads needs a number from 1 to " + std::to_string(DetectorLimits::kMaxWorkers));
      o->threads = t;
    } else if (a == "--min-score") {
      const std::string v = args.value();
      if (!parse_double(v, &o->min_score)) args.refuse("--min-score needs a number, got '" + v + "'");
    } else if (a.size() > 1 && a[0] == '-' && a[1] == '-') {
      args.refuse("unknown option " + a + " (see --help)");
    } else {
      o->inputs.push_back(a);
    }
  }
  // "-" is the usual spelling of standard output; /proc/self/fd/1 is the name the JSON writer already
  // writes through in place (a pipe, a terminal or a redirected file), and one rename cannot replace.
  if (o->json == "-") o->json = "/proc/self/fd/1";
  if (o->inputs.empty()) {
    std::fprintf(stderr, "ubd detect: no INPUT given (see --help)\n");
    return 2;
  }
  if (!o->out_dir.empty() && !kHaveVideoAndDrawing) {
    std::fprintf(stderr, "ubd detect: --out needs a build with OpenCV (this one reads PNM images only)\n");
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
  // EEXIST also means a file or a FIFO of that name: refused here, not once per output.
  if (destination_kind(path) != DestinationKind::kDirectory) {
    *error = path + " is not a directory";
    return false;
  }
  return true;
}

std::string base_name(const std::string& path) {
  std::string p = path;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  const std::size_t slash = p.find_last_of('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

// The absolute, lexically normal form of a path ("d/./x", "d//x" and "e/../d/x" are "<cwd>/d/x"),
// also when nothing is there yet.
std::string normal_path(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path whole = std::filesystem::absolute(path, ec);
  return (ec ? std::filesystem::path(path) : whole).lexically_normal().string();
}

// Whether two outputs would land on the same file, also when neither exists yet (the JSON is
// renamed into place at the end of the run, over whatever an annotated copy wrote there).
bool same_destination(const std::string& a, const std::string& b) {
  if (same_file(a, b) || normal_path(a) == normal_path(b)) return true;
  return base_name(a) == base_name(b) && same_file(parent_of(a), parent_of(b));
}

std::string stem(const std::string& name) {
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

std::string extension(const std::string& name) {
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? "" : name.substr(dot);
}

// Annotated videos are MJPG in AVI, whatever the input's container.
constexpr const char* kVideoExtension = ".avi";

// Where each input's annotated copy goes (--out), decided before anything runs: never over an
// input (or the models or the JSON), and files of the same name from different folders apart.
class OutputPlan {
 public:
  bool make(const Options& o, std::string* error) {
    std::vector<std::pair<std::string, std::string>> wanted;  // (input file, output file name)
    std::vector<std::string> protected_files = {o.model};
    if (!o.pose_model.empty()) protected_files.push_back(o.pose_model);
    for (const std::string& input : o.inputs) {
      if (input.rfind("camera:", 0) == 0) {
        wanted.emplace_back(input, "camera" + input.substr(7) + kVideoExtension);
        continue;
      }
      if (is_directory(input)) {
        for (const std::string& f : list_image_directory(input)) {
          wanted.emplace_back(f, base_name(f));
          protected_files.push_back(f);
        }
        continue;
      }
      protected_files.push_back(input);
      wanted.emplace_back(input, is_image_path(input) ? base_name(input) : stem(base_name(input)) + kVideoExtension);
    }
    // Inputs by device and inode, so that another spelling of the same file is caught too.
    std::map<std::pair<dev_t, ino_t>, std::string> inputs;
    for (const std::string& p : protected_files) {
      struct stat st {};
      if (stat(p.c_str(), &st) == 0) inputs.emplace(std::make_pair(st.st_dev, st.st_ino), p);
    }
    auto input_at = [&](const std::string& path) -> const std::string* {
      struct stat st {};
      if (stat(path.c_str(), &st) != 0) return nullptr;
      const auto it = inputs.find(std::make_pair(st.st_dev, st.st_ino));
      return it == inputs.end() ? nullptr : &it->second;
    };
    if (!o.json.empty() && input_at(o.json) != nullptr) {
      *error = "--json " + o.json + " is an input; refusing to write over it";
      return false;
    }
    if (o.out_dir.empty()) return true;
    std::set<std::string> taken;
    for (const auto& [input, name] : wanted) {
      if (outputs_.count(input) != 0) continue;  // the same input given twice: one output
      std::string candidate = name;
      for (int k = 2; taken.count(candidate) != 0; ++k)
        candidate = stem(name) + "-" + std::to_string(k) + extension(name);
      const std::string path = o.out_dir + "/" + candidate;
      if (const std::string* over = input_at(path)) {
        *error = "--out " + o.out_dir + " would write " + path + " over the input " + *over +
                 "; choose another output directory";
        return false;
      }
      if (!o.json.empty() && same_destination(path, o.json)) {
        *error = "--out would write " + path + " over the --json file";
        return false;
      }
      // An annotated image is encoded in memory, so a pipe or device takes it as it is; the AVI
      // writer seeks back to finish its headers and opens the path itself, which needs a file.
      const DestinationKind kind = extension(candidate) == kVideoExtension ? destination_kind(path)
                                                                           : DestinationKind::kAbsent;
      if (kind != DestinationKind::kAbsent && kind != DestinationKind::kRegular) {
        *error = "--out: the annotated video " + path + " would go to a " + kind_name(kind) +
                 "; a video needs a regular file (its writer seeks back to finish it)";
        return false;
      }
      if (candidate != name)
        std::fprintf(stderr, "ubd detect: %s: another input has the name %s; its annotated copy is %s\n", input.c_str(),
                     name.c_str(), path.c_str());
      taken.insert(candidate);
      outputs_[input] = path;
    }
    return true;
  }
  std::string output_for(const std::string& input) const {
    const auto it = outputs_.find(input);
    return it == outputs_.end() ? std::string() : it->second;
  }

 private:
  std::map<std::string, std::string> outputs_;
};

// The annotation seam: detection-describing steps (e.g. pose) are created here. A pose model
// named on the command line that cannot be used is an error; the default one missing is a note.
bool make_annotators(const Options& options, std::vector<std::unique_ptr<DetectionAnnotator>>* out) {
  if (!options.pose) return true;
  std::string error;
  if (auto pose = make_pose_annotator(options.pose_model, &error)) {
    out->push_back(std::move(pose));
    return true;
  }
  if (!options.pose_model.empty()) {
    std::fprintf(stderr, "ubd detect: --pose-model: %s\n", error.c_str());
    return false;
  }
  std::fprintf(stderr, "ubd detect: no pose classification (use --no-pose to silence this): %s\n", error.c_str());
  return true;
}

// A bundle detection's origin: which member found it and, when that member's boxes are mapped
// to the upper-body square, its own box under the member's label ("member_box" if unnamed).
std::string bundle_json_fields(const DetectorModel& model, const Detection& d) {
  char buf[256];
  int n = std::snprintf(buf, sizeof buf, "\"member\": %d", d.member);
  const MemberMapping& m = model.mapping(d.member);
  if (!m.identity_box())
    std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n),
                  ", \"%s\": {\"x\": %.3f, \"y\": %.3f, \"w\": %.3f, \"h\": %.3f}", m.label[0] ? m.label : "member_box",
                  d.source.x, d.source.y, d.source.w, d.source.h);
  return buf;
}

class DetectRun {
 public:
  DetectRun(const Options& o, const DetectorModel& model, const OutputPlan& plan,
            std::vector<std::unique_ptr<DetectionAnnotator>> annotators)
      : options_(o), model_(model), plan_(plan), session_(model, o.threads), annotators_(std::move(annotators)) {
    for (const auto& a : annotators_) annotator_views_.push_back(a.get());
  }
  bool open_outputs();
  // Processes one input; every failure is reported and counted, never thrown.
  void run_input(const std::string& input);
  // Closes the outputs; the exit status of the run.
  int finish();
  bool output_failed() const { return output_failed_; }

 private:
  void run_source(const std::string& input);
  void process(const Frame& frame, const FrameSource& source, bool print);
  // Reports and counts a failure; fail() also gives it a JSON record of its own.
  void report(const std::string& message);
  void fail(const std::string& name, bool index_name, const std::string& message);
  // Writes the annotated copy and returns its path. A still image's failure comes back in
  // *still_error, for the image's own record; a video's is reported once, as the video's.
  std::string write_annotated(const Frame& frame, const FrameSource& source,
                              const std::vector<AnnotatedDetection>& dets, std::string* still_error);
  void close_video(bool keep);

  const Options& options_;
  const DetectorModel& model_;
  const OutputPlan& plan_;
  DetectorSession session_;
  std::vector<std::unique_ptr<DetectionAnnotator>> annotators_;
  std::vector<const DetectionAnnotator*> annotator_views_;
  DetectionJsonWriter json_;
#if UBD_CLI_OPENCV
  cv::VideoWriter video_;
#endif
  OutputFile video_file_;
  bool video_failed_ = false;
  std::string error_;
  int failures_ = 0;
  bool output_failed_ = false;  // a write failed: stop, nothing more can be recorded
  bool progress_line_ = false;
  int stdout_errno_ = 0;  // why printing failed, kept from when it did
};

bool DetectRun::open_outputs() {
  // The JSON file's folder is created like --out's, so `--json out/a.json --out out` works
  // on a fresh checkout.
  const std::size_t slash = options_.json.find_last_of('/');
  const std::string json_dir = slash == std::string::npos ? std::string() : options_.json.substr(0, slash);
  // --out is checked before the JSON opens, so that a refused folder leaves no JSON behind.
  const bool ok = (json_dir.empty() || make_directories(json_dir, &error_)) &&
                  (options_.out_dir.empty() ||
                   (make_directories(options_.out_dir, &error_) && can_create_files_in(options_.out_dir, &error_))) &&
                  (options_.json.empty() || json_.open(options_.json, &error_));
  if (!ok) std::fprintf(stderr, "ubd detect: %s\n", error_.c_str());
  return ok;
}

void DetectRun::report(const std::string& message) {
  std::fprintf(stderr, "%subd detect: %s\n", progress_line_ ? "\n" : "", message.c_str());
  ++failures_;
}

void DetectRun::fail(const std::string& name, bool index_name, const std::string& message) {
  report(message);
  if (!json_.write_error(name, index_name, message)) {
    std::fprintf(stderr, "ubd detect: %s\n", json_.error().c_str());
    output_failed_ = true;
  }
}

void DetectRun::process(const Frame& frame, const FrameSource& source, bool print) {
  const FrameImage& bgr = frame.bgr;
  const ImageView view = bgr_view(bgr);
  Detections found;
  double ms = 0;
  const Status s = session_.detect(view, &found, &ms);
  // A frame smaller than the model has no window: an empty record, not a failure.
  if (s == Status::kFrameTooSmall) found.count = 0;
  if (s != Status::kOk && s != Status::kFrameTooSmall) {
    char size[48];
    std::snprintf(size, sizeof size, " (%dx%d): ", bgr.cols, bgr.rows);
    fail(frame.name, frame.from_stream, frame.name + size + session_.error());
    return;
  }
  // Detections come sorted by score: the kept ones are a prefix.
  int kept = 0;
  while (kept < found.count && found.items[kept].score >= options_.min_score) ++kept;
  std::vector<AnnotatedDetection> dets(static_cast<std::size_t>(kept));
  for (int i = 0; i < kept; ++i) {
    AnnotatedDetection& d = dets[static_cast<std::size_t>(i)];
    d.detection = found.items[i];
    if (model_.is_bundle()) d.json_fields = bundle_json_fields(model_, d.detection);
  }
  for (const auto& a : annotators_) {
    if (!a->annotate(view, bgr, &dets, &error_))
      std::fprintf(stderr, "ubd detect: %s: %s\n", frame.name.c_str(), error_.c_str());
  }
  std::string extra;
  if (!options_.out_dir.empty()) {
    std::string copy_error;
    const std::string written = write_annotated(frame, source, dets, &copy_error);
    // One record per image: the detections stand even when their drawing could not be written.
    if (!copy_error.empty()) {
      report(copy_error);
      extra = "\"annotated_error\": " + json_string(copy_error);
    } else if (!written.empty() && !frame.from_stream) {
      extra = "\"annotated\": " + json_string(written);
    }
  }
  if (!json_.write_frame(frame.name, frame.from_stream, bgr.cols, bgr.rows, ms, dets, extra)) {
    std::fprintf(stderr, "ubd detect: %s\n", json_.error().c_str());
    output_failed_ = true;
    return;
  }
  if (print) {
    std::printf("%s: %dx%d, %d detections, %.2f ms\n", frame.name.c_str(), bgr.cols, bgr.rows, found.count, ms);
    for (const AnnotatedDetection& d : dets) {
      char member[24] = "";
      if (model_.is_bundle()) std::snprintf(member, sizeof member, " member %d", d.detection.member);
      std::printf("  x %.1f y %.1f w %.1f h %.1f score %.2f%s%s%s\n", d.detection.box.x, d.detection.box.y,
                  d.detection.box.w, d.detection.box.h, d.detection.score, member, d.label.empty() ? "" : " ",
                  d.label.c_str());
    }
    // A stdout that takes no more (`| head`: SIGPIPE is ignored) stops the run like a full disk;
    // finish() says so.
    if (std::ferror(stdout) != 0) {
      stdout_errno_ = errno;
      output_failed_ = true;
    }
  }
}

std::string DetectRun::write_annotated(const Frame& frame, const FrameSource& source,
                                       const std::vector<AnnotatedDetection>& dets, std::string* still_error) {
#if UBD_CLI_OPENCV
  cv::Mat canvas = frame.bgr.clone();
  draw_detections(canvas, dets, annotator_views_);
  const std::string path = plan_.output_for(frame.from_stream ? source.input() : frame.input);
  if (!frame.from_stream) {
    std::vector<unsigned char> encoded;
    std::string error;
    bool ok = false;
    try {
      ok = cv::imencode(extension(path), canvas, encoded);
    } catch (const std::exception& e) {
      error = one_line(e.what());
    }
    if (!ok) {
      *still_error = "cannot encode the annotated copy " + path + (error.empty() ? "" : ": " + error);
      return "";
    }
    OutputFile out;
    if (!out.open(path, &error) || !out.write(encoded.data(), encoded.size(), &error) || !out.commit(&error)) {
      *still_error = "cannot write the annotated copy: " + error;
      return "";
    }
    return path;
  }
  if (video_failed_) return "";
  if (!video_.isOpened()) {
    std::string error;
    const double fps = source.fps() > 0 ? source.fps() : 25.0;
    bool ok = video_file_.open(path, &error);
    if (ok) {
      video_file_.release_stream();  // the encoder writes the temporary file itself
      ok = video_.open(video_file_.temp_path(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, canvas.size());
      if (!ok) error = "the encoder cannot open it";
    }
    if (!ok) {
      video_failed_ = true;
      video_file_.abandon();
      fail(source.input(), false, "cannot write the annotated video " + path + ": " + error);
      return "";
    }
  }
  video_.write(canvas);
  return path;
#else
  (void)frame;
  (void)source;
  (void)dets;
  (void)still_error;
  return "";
#endif
}

void DetectRun::close_video(bool keep) {
#if UBD_CLI_OPENCV
  if (!video_.isOpened()) {
    video_file_.abandon();
    return;
  }
  video_.release();
  std::string error;
  if (!keep) {
    video_file_.abandon();
  } else if (!riff_file_is_whole(video_file_.temp_path(), &error)) {
    const std::string destination = video_file_.destination();
    video_file_.abandon();
    fail(destination, false, "cannot write the annotated video " + destination + ": " + error);
  } else if (!video_file_.commit(&error)) {
    fail(video_file_.destination(), false, "cannot write the annotated video: " + error);
  }
#else
  (void)keep;
#endif
}

void DetectRun::run_input(const std::string& input) {
  try {
    run_source(input);
  } catch (const std::bad_alloc&) {
    close_video(false);
    fail(input, false, input + ": out of memory");
  } catch (const std::exception& e) {
    close_video(false);
    fail(input, false, input + ": " + one_line(e.what()));
  }
}

void DetectRun::run_source(const std::string& input) {
  FrameSource source;
  if (!source.open(input, &error_)) {
    fail(input, false, error_);
    return;
  }
  const bool quiet = !options_.json.empty() || !options_.out_dir.empty();
  const bool many = source.kind() == SourceKind::kDirectory || source.kind() == SourceKind::kVideo;
  std::unique_ptr<Progress> progress;
  std::size_t expected = source.expected_frames();
  if (quiet && many) {
    std::size_t total = expected;
    if (options_.max_frames > 0 && source.kind() == SourceKind::kVideo)
      total = std::min<std::size_t>(total, static_cast<std::size_t>(options_.max_frames));
    progress = std::make_unique<Progress>(base_name(input), total);
    progress_line_ = true;
  }
  const bool stream = source.kind() == SourceKind::kVideo || source.kind() == SourceKind::kCamera;
  // Real time: video frame i is due i / fps after the first one; frames already past are
  // skipped undecoded. A camera keeps only its freshest frame (FrameSource), so it needs no
  // skipping here, and its unseen frames are not counted.
  const bool real_time = source.kind() == SourceKind::kVideo && !options_.every_frame;
  const double period_ms = 1000.0 / (source.fps() > 0 ? source.fps() : 30.0);
  double start_ms = -1;
  long dropped = 0;
  Frame frame;
  long frames = 0;
  bool limited = false;
  video_failed_ = false;
  for (;;) {
    if (interrupted() || output_failed_) break;
    if (stream && options_.max_frames > 0 && frames >= options_.max_frames) {
      limited = true;
      break;
    }
    if (real_time && start_ms >= 0) {
      const long due = static_cast<long>((monotonic_ms() - start_ms) / period_ms);
      bool more = true;
      while (source.stream_index() < due && (more = source.skip())) ++dropped;
      if (!more) break;
    }
    const FrameSource::Next next = source.next(&frame);
    if (stream && start_ms < 0) start_ms = monotonic_ms();
    if (next == FrameSource::Next::kEnd) break;
    if (next == FrameSource::Next::kUnreadable) {
      fail(stream ? input : source.current_path(), false, source.error());
      if (stream) break;
    } else {
      if (!source.warning().empty())
        std::fprintf(stderr, "%subd detect: %s\n", progress ? "\n" : "", source.warning().c_str());
      process(frame, source, !quiet);
      ++frames;
    }
    if (progress) progress->tick();
  }
  if (progress) progress->done();
  progress_line_ = false;
  close_video(!interrupted() && !output_failed_);
  if (stream && start_ms >= 0) {
    const double seconds = (monotonic_ms() - start_ms) / 1000.0;
    std::fprintf(stderr, "ubd detect: %s: %ld frames in %.2f s (%.1f fps)", input.c_str(), frames, seconds,
                 seconds > 0 ? frames / seconds : 0.0);
    if (real_time) std::fprintf(stderr, ", %ld dropped to keep up (--every-frame processes all)", dropped);
    std::fprintf(stderr, "\n");
  }
  // A video that ends before the frame count its container declares is damaged or truncated.
  const long seen = frames + dropped;
  if (source.kind() == SourceKind::kVideo && !limited && !interrupted() && !output_failed_ && expected > 0 &&
      static_cast<std::size_t>(seen) < expected) {
    fail(input, false,
         input + ": the video ended after " + std::to_string(seen) + " of its " + std::to_string(expected) +
             " frames (truncated or damaged)");
  }
}

int DetectRun::finish() {
  const int sig = interrupt_signal();
  const char* by = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : sig == SIGHUP ? "SIGHUP" : nullptr;
  if (!output_failed_ && !json_.close(&error_, by)) {
    std::fprintf(stderr, "ubd detect: %s\n", error_.c_str());
    output_failed_ = true;
  }
  if (sig != 0) {
    std::fprintf(stderr, "ubd detect: interrupted (signal %d)%s\n", sig,
                 options_.json.empty() ? "" : "; the JSON holds the records so far");
    return 128 + sig;
  }
  // Printed detections (no --json/--out): stdout must have taken them (`> /dev/full`).
  if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
    std::fprintf(stderr, "ubd detect: cannot write to stdout: %s\n",
                 std::strerror(stdout_errno_ ? stdout_errno_ : errno));
    return 2;
  }
  if (output_failed_) return 2;
  return failures_ == 0 ? 0 : 1;
}

int run_detect_checked(int argc, char** argv) {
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
      return 2;
    }
  }
  MappedFile blob;
  if (!blob.open(options.model.c_str())) {
    std::fprintf(stderr, "ubd detect: cannot read model %s: %s\n", options.model.c_str(), blob.error().c_str());
    return 2;
  }
  DetectorModel model;
  if (model.open(blob.data(), blob.size()) != Status::kOk) {
    std::fprintf(stderr, "ubd detect: bad model blob %s: %s\n", options.model.c_str(), model.error());
    return 2;
  }
  model.set_arithmetic(arithmetic);
  OutputPlan plan;
  if (!plan.make(options, &error)) {
    std::fprintf(stderr, "ubd detect: %s\n", error.c_str());
    return 2;
  }
  std::vector<std::unique_ptr<DetectionAnnotator>> annotators;
  if (!make_annotators(options, &annotators)) return 2;

  install_interrupt_handlers();
  DetectRun run(options, model, plan, std::move(annotators));
  // A signal while a FIFO waits for its reader is an interruption, not an unusable output.
  if (!run.open_outputs()) return interrupted() ? 128 + interrupt_signal() : 2;
  for (const std::string& input : options.inputs) {
    if (interrupted() || run.output_failed()) break;
    run.run_input(input);
  }
  return run.finish();
}

int run_detect(int argc, char** argv) { return run_guarded("ubd detect", run_detect_checked, argc, argv); }

}  // namespace
}  // namespace ubd::cli

UBD_COMMAND(detect, "detect people in images, directories, videos or camera:N", ubd::cli::run_detect);
