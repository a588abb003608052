// `ubd classify [--model POSE_BLOB] --boxes BOXES.csv [--json OUT.json]`: upper-body
// orientation of given boxes (e.g. from another detector or a tracker).
// BOXES.csv: header `image,x,y,w,h`, one upper-body box per row in the toolbox convention
// (0-based continuous pixels); image paths relative to the CSV's directory unless absolute.
// Output: one JSON record per row,
//   {"image":..,"x":..,"y":..,"w":..,"h":..,"label":"SW","scores":{"N":..,...}}
// written as a JSON array to --json (or stdout). A row whose box the engine rejects gets
// "error" instead of label/scores, and the command exits with status 1 at the end.
// SIGINT / SIGTERM / SIGHUP stop the run at the next row (or end a wait for the CSV or an image
// that is a named pipe): nothing is written, since a JSON of some rows would read as a whole
// answer, and the exit status is 128 + the signal.
// OpenCV only decodes images here; all the work is the engine's.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "engine/cli/box_csv.h"
#include "engine/cli/command.h"
#include "engine/cli/detection_json.h"
#include "engine/cli/frame_image.h"
#include "engine/cli/option_reader.h"
#include "engine/cli/output_file.h"
#include "engine/cli/pose_engine.h"
#include "engine/cli/text_options.h"

namespace ubd::cli {
namespace {

// The run stopped for a signal: one line, no output, 128 + N.
int interrupted_exit(std::size_t rows_done, std::size_t rows) {
  const int sig = interrupt_signal();
  std::fprintf(stderr, "ubd classify: interrupted (signal %d) after %zu of %zu rows; no JSON written\n", sig, rows_done,
               rows);
  return 128 + sig;
}

// Exit status: 0 every row classified, 1 some rows failed (each has an "error" record),
// 2 nothing could run (usage, model, CSV, output), 128 + N interrupted by signal N.
int run_classify_checked(int argc, char** argv) {
  std::string model_path = default_pose_model(), boxes_path, json_path;
  const TextOption text_options[] = {{"--model", &model_path}, {"--boxes", &boxes_path}, {"--json", &json_path}};
  OptionReader args("ubd classify", argc, argv);
  while (args.next()) {
    const std::string& a = args.option();
    if (std::string* slot = text_option_slot(text_options, a)) {
      *slot = args.value();
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "usage: ubd classify [--model POSE_BLOB] --boxes BOXES.csv [--json OUT.json]\n"
          "  BOXES.csv: header image,x,y,w,h; one upper-body box per row (0-based pixels).\n"
          "  Default model: %s\n"
          "  A row that fails (image unreadable, box rejected) gets an \"error\" record and a line on\n"
          "  stderr; the others go on. --json is written to a temporary file and renamed when done.\n"
          "  SIGINT/SIGTERM: the run stops at the next row and writes nothing.\n"
          "  Exit status: 0 all rows classified, 1 some rows failed, 2 nothing could run,\n"
          "  128+N interrupted by signal N.\n",
          default_pose_model().c_str());
      return 0;
    } else {
      std::fprintf(stderr, "ubd classify: unknown option %s (see --help)\n", a.c_str());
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
  install_interrupt_handlers();
  std::string error;
  PoseEngine engine;
  if (!engine.load(model_path, &error)) {
    std::fprintf(stderr, "ubd classify: %s\n", error.c_str());
    return 2;
  }
  PoseClassifier& classifier = engine.classifier;
  Status s = Status::kOk;
  std::vector<BoxRow> rows;
  const bool read = read_boxes(boxes_path, &rows, &error);
  // A signal during a read (a CSV that is a named pipe) ends it early: not the end of the list.
  if (interrupted()) return interrupted_exit(0, rows.size());
  if (!read) {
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
    if (interrupted()) return interrupted_exit(i, rows.size());
    const BoxRow& r = rows[i];
    if (r.image != loaded_path) {  // consecutive rows of one image decode it once
      img = FrameImage();
      decode_error.clear();
      if (!decode_image_file(r.image, &img, &decode_error)) img = FrameImage();
      loaded_path = r.image;
      if (interrupted()) return interrupted_exit(i, rows.size());  // the decode's failure is the signal's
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
      json << "\"label\": \"" << pose_class_name(res.label) << "\", \"scores\": " << pose_scores_json(res) << "}";
    }
    json << (i + 1 < rows.size() ? ",\n" : "\n");
  }
  json << "]\n";
  if (interrupted()) return interrupted_exit(rows.size(), rows.size());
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

int run_classify(int argc, char** argv) { return run_guarded("ubd classify", run_classify_checked, argc, argv); }

}  // namespace

UBD_COMMAND(classify, "upper-body orientation (8 classes) of boxes listed in a CSV", run_classify);

}  // namespace ubd::cli
