// `ubd-offline tighten-cascade`: raises an existing detector blob's soft-cascade thresholds
// by direct backward pruning (CascadeRule::kTight, models/trainer/cascade_calibration.h)
// without retraining. The training positives are recomputed exactly as train-detector makes
// them for the blob's shape (same crops, rotations, mirrors and seeded edge cuts: give the
// training run's options), traced through the blob's trees, and only the stage thresholds
// (and the CRC) of the output differ from the input. --rule toolbox re-derives the trainer's
// own thresholds with another rejected fraction instead (with 0.01, the trainer's, it gives
// the input back byte for byte). --cv prints the two-fold table that the parameter is chosen
// from (models/trainer/tighten_folds.h).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/cli/command.h"
#include "engine/cli/input_file.h"
#include "engine/cli/option_reader.h"
#include "engine/cli/output_file.h"
#include "engine/cli/number_text.h"
#include "models/cli/positive_options.h"
#include "models/common/plot.h"
#include "models/trainer/blob_cascade.h"
#include "models/trainer/image_folder.h"
#include "models/trainer/parallel.h"
#include "models/trainer/tighten_folds.h"
#include "models/trainer/training_positives.h"
#include "models/trainer/training_windows.h"

namespace {
using namespace ubd::train;
using ubd::cli::parse_double;
using ubd::cli::parse_double_list;
using ubd::cli::parse_int;

constexpr const char* kUsage =
    "usage: ubd-offline tighten-cascade --model BLOB --shape upperbody|halfbody|fullbody --pos DIR|--pos-boxes CSV\n"
    "                                   [--out BLOB] [options]\n"
    "  Raises each stage threshold of BLOB's soft cascade to the lowest running score of the kept\n"
    "  training positives (direct backward pruning); trees, leaves and parameters stay byte for byte.\n"
    "  The positives must be given as the blob was trained (train-detector's options below).\n"
    "  --keep F             fraction of the positives the blob passes that must still pass, those\n"
    "                       with the highest final scores (0 < F <= 1, default 0.99)\n"
    "  --rule tight|toolbox tight (default): the above; toolbox: the trainer's rule (-1, relaxed to\n"
    "                       keep all but --reject F of the positives, those dipping lowest; default 0.01)\n"
    "  --out BLOB           write the tightened blob (without it: report only)\n"
    "  --pos DIR --extra-pos DIR --pos-boxes CSV (repeatable) --pos-root DIR --max-pos-boxes N\n"
    "  --max-pos-images N --rotations LIST --edge-cut F --edge-cut-cells B,S --seed N\n"
    "                       the positives, as for train-detector (the edge cuts depend on --seed)\n"
    "  --neg DIR            person-free images: report the stages run per random negative window\n"
    "  --neg-windows N      random negative windows (default 5000)   --max-neg-images N\n"
    "  --cv LIST            two-fold table over the positive crops for these --keep (or --reject)\n"
    "                       values (e.g. 0.95,0.98,0.99,0.995,1); --plot PNG draws it\n"
    "  --min-pos N          refuse fewer positive windows (default 1)   --threads N (default: all cores)\n";

[[noreturn]] void usage_error(const std::string& message) {
  std::fprintf(stderr, "tighten-cascade: %s\n", message.c_str());
  std::exit(2);
}

int whole(const std::string& option, const char* text) {
  int v = 0;
  if (!parse_int(text, &v)) usage_error(option + " expects an integer, got '" + text + "'");
  return v;
}

std::uint32_t model_kind(const std::vector<std::uint8_t>& blob) {
  std::uint32_t kind = 0;
  if (blob.size() >= ubd::blob::kHeaderBytes) std::memcpy(&kind, blob.data() + 12, sizeof kind);
  return kind;
}

double fraction(std::size_t part, std::size_t whole_count) {
  return whole_count ? static_cast<double>(part) / static_cast<double>(whole_count) : 0.0;
}

bool write_cv_plot(const std::vector<FoldFigures>& rows, const char* parameter, const std::string& png,
                   std::string* error) {
  ubd::plot::LineChart chart;
  chart.title = "two-fold: held-out positive loss against negative cost";
  chart.x_label = "held-out positive windows rejected (%)";
  chart.y_label = "stages per negative window";
  ubd::plot::Series s;
  char label[96];
  std::snprintf(label, sizeof label, "%s %g .. %g", parameter, rows.front().parameter, rows.back().parameter);
  s.label = label;
  double x_max = 1, y_max = 1;
  for (const FoldFigures& r : rows) {
    s.x.push_back(100 * r.held_out_rejection);
    s.y.push_back(r.negative_mean_stages);
    x_max = std::max(x_max, 100 * r.held_out_rejection * 1.1);
    y_max = std::max(y_max, r.negative_mean_stages * 1.1);
  }
  chart.series.push_back(s);
  chart.x_max = x_max;
  chart.y_max = y_max;
  return ubd::plot::write_line_chart(chart, png, error);
}

int run_tighten_cascade(int argc, char** argv) {
  TrainerConfig cfg;
  cfg.threads = default_thread_count();
  cfg.min_positives = 1;
  std::string model_path, out_path, neg_dir, plot_path, shape;
  double keep = 0.99, reject = 0.01;
  bool toolbox = false;
  int neg_windows = 5000, max_neg_images = 0;
  std::vector<double> cv_keeps;
  ubd::cli::OptionReader args("tighten-cascade", argc, argv);
  while (args.next()) {
    const std::string& a = args.option();
    if (ubd::cli::read_positive_option(args, &cfg)) continue;
    if (a == "--help" || a == "-h") {
      std::printf("%s", kUsage);
      return 0;
    } else if (a == "--model") model_path = args.value();
    else if (a == "--out") out_path = args.value();
    else if (a == "--shape") shape = args.value();
    else if (a == "--neg") neg_dir = args.value();
    else if (a == "--neg-windows") neg_windows = whole(a, args.value());
    else if (a == "--max-neg-images") max_neg_images = whole(a, args.value());
    else if (a == "--plot") plot_path = args.value();
    else if (a == "--keep") {
      const char* v = args.value();
      if (!parse_double(v, &keep, 0, 1) || !(keep > 0)) usage_error("--keep expects a fraction in (0, 1]");
    } else if (a == "--reject") {
      const char* v = args.value();
      if (!parse_double(v, &reject, 0, 1) || !(reject < 1)) usage_error("--reject expects a fraction in [0, 1)");
    } else if (a == "--rule") {
      const std::string v = args.value();
      if (v != "tight" && v != "toolbox") usage_error("--rule is tight or toolbox");
      toolbox = v == "toolbox";
    } else if (a == "--cv") {
      if (!parse_double_list(args.value(), &cv_keeps, 0, 1))
        usage_error("--cv expects a comma list of fractions in [0, 1]");
    } else {
      std::fprintf(stderr, "tighten-cascade: unknown option %s\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (model_path.empty() || shape.empty() || (cfg.positives_dir.empty() && cfg.positive_box_csvs.empty())) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  if (shape == "upperbody") cfg.shape = WindowShape::kUpperBody;
  else if (shape == "halfbody") cfg.shape = WindowShape::kHalfBody;
  else if (shape == "fullbody") cfg.shape = WindowShape::kFullBody;
  else usage_error("--shape is upperbody, halfbody or fullbody");
  if (cfg.threads < 1) usage_error("--threads must be >= 1");
  if (neg_windows < 1) usage_error("--neg-windows must be >= 1");
  if (cfg.max_positive_boxes < 0 || cfg.max_positive_images < 0 || max_neg_images < 0)
    usage_error("--max-* limits must be >= 0");
  if (!plot_path.empty() && cv_keeps.empty()) usage_error("--plot draws the --cv table: give --cv");

  // The output folder is checked before the minutes of feature computation.
  const std::filesystem::path out_dir = std::filesystem::path(out_path).parent_path();
  if (!out_path.empty() && !out_dir.empty() && !std::filesystem::is_directory(out_dir)) {
    std::fprintf(stderr, "tighten-cascade: %s: no such folder for the output\n", out_dir.string().c_str());
    return 1;
  }
  std::vector<std::uint8_t> blob;
  std::string read_error;
  if (!ubd::cli::read_whole_file(model_path, &blob, &read_error)) {
    std::fprintf(stderr, "tighten-cascade: %s\n", read_error.c_str());
    return 1;
  }
  if (model_kind(blob) == ubd::blob::kKindDetectorBundle) {
    std::fprintf(stderr, "tighten-cascade: %s: a detector bundle; tighten its member blobs, then bundle them\n",
                 model_path.c_str());
    return 1;
  }
  // A copy the model views point into, aligned for every section type.
  std::vector<std::uint8_t> view(blob);
  ubd::CascadeModel model;
  if (model.open(view.data(), view.size()) != ubd::Status::kOk) {
    std::fprintf(stderr, "tighten-cascade: %s: %s\n", model_path.c_str(), model.error());
    return 1;
  }
  cfg.geometry = window_geometry(cfg.shape);
  cfg.channels = model.channel_config();
  std::string error;
  if (!check_blob_geometry(model, cfg.geometry, &error)) {
    std::fprintf(stderr, "tighten-cascade: %s: not a %s blob: %s\n", model_path.c_str(), shape.c_str(), error.c_str());
    return 1;
  }

  TrainingPositives positives;
  if (!collect_training_positives(cfg, &positives, &error)) {
    std::fprintf(stderr, "tighten-cascade: %s\n", error.c_str());
    return 1;
  }
  const FeatureSetup setup{cfg.channels, detector_pyramid(cfg.geometry), cfg.geometry};
  std::vector<float> xp, xn;
  if (!compute_window_features(positives.images, positives.jobs, setup, cfg.threads, "positive windows", &xp, &error)) {
    std::fprintf(stderr, "tighten-cascade: %s\n", error.c_str());
    return 1;
  }
  if (!neg_dir.empty()) {
    std::vector<std::string> neg;
    std::vector<WindowJob> jobs;
    bool listed = list_images(neg_dir, &neg, &error);
    if (listed && max_neg_images > 0 && static_cast<int>(neg.size()) > max_neg_images)
      neg.resize(static_cast<std::size_t>(max_neg_images));
    if (!listed || !random_negative_jobs(neg, 0, neg_windows, cfg.seed, cfg.geometry, &jobs, &error)) {
      std::fprintf(stderr, "tighten-cascade: %s\n", error.c_str());
      return 1;
    }
    if (!compute_window_features(neg, jobs, setup, cfg.threads, "negative windows", &xn, &error)) {
      std::fprintf(stderr, "tighten-cascade: %s\n", error.c_str());
      return 1;
    }
  }

  const BlobCascadeTraces pos_traces(model, cfg.geometry, xp), neg_traces(model, cfg.geometry, xn);
  const ScoreTraces* negatives = neg_dir.empty() ? nullptr : &neg_traces;
  const std::vector<float> base(model.stage_thresholds(), model.stage_thresholds() + model.tree_count());
  const CascadeCost base_pos = cascade_cost(pos_traces, base, cfg.threads);
  std::printf("%s: %d trees, %zu positive windows from %zu images; the blob rejects %.2f%% of them\n",
              model_path.c_str(), model.tree_count(), base_pos.samples, positives.images.size(),
              100 * fraction(base_pos.rejected, base_pos.samples));
  CascadeCost base_neg;
  if (negatives) {
    base_neg = cascade_cost(*negatives, base, cfg.threads);
    std::printf("negative windows: %zu, the blob passes %.3f%% after %.2f stages per window on average\n",
                base_neg.samples, 100 * (1 - fraction(base_neg.rejected, base_neg.samples)), base_neg.mean_stages);
  }

  const char* parameter = toolbox ? "reject" : "keep";
  // The thresholds of the chosen rule for one parameter value, fitted on `fit` (all positives when null).
  auto fit_thresholds = [&](double value, const std::vector<std::size_t>* fit, std::string* summary) {
    std::vector<float> out;
    char buf[200];
    if (toolbox) {
      const ToolboxResult r = toolbox_stage_thresholds(pos_traces, value, cfg.threads, &out, fit);
      std::snprintf(buf, sizeof buf, "%d stages relaxed below -1, the lowest %.3f", r.relaxed_stages,
                    r.lowest_threshold);
    } else {
      const TightenResult r = tighten_stage_thresholds(pos_traces, base, value, cfg.threads, &out, fit);
      std::snprintf(buf, sizeof buf, "%zu of the %zu passing positives kept, %d stages raised", r.kept, r.passing,
                    r.raised_stages);
    }
    if (summary) *summary = buf;
    return out;
  };

  if (!cv_keeps.empty()) {
    std::vector<int> image_of(positives.jobs.size());
    for (std::size_t i = 0; i < positives.jobs.size(); ++i) image_of[i] = positives.jobs[i].image;
    const ThresholdFit fit = [&](double value, const std::vector<std::size_t>& samples) {
      return fit_thresholds(value, &samples, nullptr);
    };
    const std::vector<FoldFigures> rows = two_fold_figures(pos_traces, image_of, negatives, base, cv_keeps, fit,
                                                           cfg.threads);
    std::printf("\ntwo-fold over the positive crops (blocks of %d images), rule %s:\n", kFoldBlock,
                toolbox ? "toolbox" : "tight");
    std::printf(
        "| %s | held-out positives rejected | by the blob's thresholds | negatives passing |"
        " stages per negative |\n|---|---|---|---|---|\n",
        parameter);
    for (const FoldFigures& r : rows)
      std::printf("| %g | %.2f%% | %.2f%% | %.3f%% | %.2f |\n", r.parameter, 100 * r.held_out_rejection,
                  100 * r.base_held_out_rejection, 100 * r.negative_pass, r.negative_mean_stages);
    if (negatives)
      std::printf("| blob | - | - | %.3f%% | %.2f |\n", 100 * (1 - fraction(base_neg.rejected, base_neg.samples)),
                  base_neg.mean_stages);
    if (!plot_path.empty() && !write_cv_plot(rows, parameter, plot_path, &error)) {
      std::fprintf(stderr, "tighten-cascade: %s\n", error.c_str());
      return 1;
    }
  }

  std::string summary;
  const double value = toolbox ? reject : keep;
  const std::vector<float> tight = fit_thresholds(value, nullptr, &summary);
  int raised = 0, lowered = 0;
  for (std::size_t t = 0; t < tight.size(); ++t) raised += tight[t] > base[t], lowered += tight[t] < base[t];
  const CascadeCost tight_pos = cascade_cost(pos_traces, tight, cfg.threads);
  std::printf(
      "\n%s %g: %s; against the blob %d of %d stages raised, %d lowered; rejects %.2f%% of the training "
      "positive windows",
      parameter, value, summary.c_str(), raised, model.tree_count(), lowered,
      100 * fraction(tight_pos.rejected, tight_pos.samples));
  if (negatives) {
    const CascadeCost n = cascade_cost(*negatives, tight, cfg.threads);
    std::printf("; negatives: %.3f%% pass, %.2f stages per window", 100 * (1 - fraction(n.rejected, n.samples)),
                n.mean_stages);
  }
  std::printf("\n");
  if (out_path.empty()) return 0;
  if (!replace_stage_thresholds(&blob, tight, &error)) {
    std::fprintf(stderr, "tighten-cascade: %s: %s\n", model_path.c_str(), error.c_str());
    return 1;
  }
  if (!ubd::cli::write_file_atomically(out_path, std::string(blob.begin(), blob.end()), &error)) {
    std::fprintf(stderr, "tighten-cascade: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s (%zu bytes)\n", out_path.c_str(), blob.size());
  return 0;
}

}  // namespace

// Registered by hand: UBD_COMMAND stringifies an identifier and the name has a hyphen.
static const int kTightenCascadeRegistered = ubd::cli::register_command(
    "tighten-cascade",
    "re-derive a detector blob's soft-cascade thresholds from its training positives (no retraining)",
    run_tighten_cascade);
