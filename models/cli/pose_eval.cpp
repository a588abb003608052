// `ubd-offline eval-pose`: the paper's Table 1 on our data (11 feature rows x {LASSO homotopy,
// pseudoinverse}: dims, acc.1, acc.2 with bootstrap intervals), confusion matrices (PNG +
// text), data-mix comparison, the learning curve over 200..400 columns per class + all
// (PNG), and cross-validation on VIPeR with both views of a person on the same side.
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <sys/stat.h>

#include "engine/cli/command.h"
#include "models/cli/pose_args.h"
#include "models/cli/pose_engine_eval.h"
#include "models/pose/pose_blob_export.h"
#include "models/pose/pose_detected.h"
#include "models/common/plot.h"
#include "platform/clock.h"

namespace ubd::cli {
namespace {

using pose::Accuracies;
using pose::PoseData;

std::vector<PoseFeatureSpec> table1_rows() {
  std::vector<PoseFeatureSpec> rows{{PoseFeatureKind::kHog, false}};
  for (bool ms : {false, true})
    for (PoseFeatureKind k : {PoseFeatureKind::kGmHog, PoseFeatureKind::kGreyGmHog, PoseFeatureKind::kGreyGmHogLbp,
                              PoseFeatureKind::kGmHogLbp})
      rows.push_back({k, ms});
  return rows;
}

std::string cell(const Accuracies& a) { return pose::format_interval(a.acc1) + " | " + pose::format_interval(a.acc2); }

void write_confusion(const std::string& dir, const std::string& stem, const std::string& title,
                     const std::vector<int>& truth, const std::vector<int>& pred) {
  const pose::Confusion c = pose::confusion_matrix(truth, pred);
  std::string error;
  if (!pose::write_confusion_png(c, title, dir + "/" + stem + ".png", &error))
    std::fprintf(stderr, "%s\n", error.c_str());
  std::ofstream(dir + "/" + stem + ".txt") << title << "\n" << pose::confusion_text(c);
}

// Table 1: every feature row trained on the chosen mix, scored on the test set.
void table1(const PoseArgs& args, const PoseData& data, std::ofstream& md) {
  const std::vector<PoseFeatureSpec> rows = args.features.empty() ? table1_rows() : args.features;
  const std::vector<std::size_t> train = pose::training_pool(data, args.mix);
  md << "## Table 1 — test: " << data.test_name << " (" << data.test.size()
     << " people), train: " << pose::mix_name(args.mix) << ", " << train.size() << " columns\n\n"
     << "acc.1 / acc.2 with 95% bootstrap intervals; LASSO = homotopy, lambda " << args.solver.lasso.lambda
     << ", at most " << args.solver.lasso.max_active << " nonzeros; pinv rank "
     << (args.solver.pinv_rank ? std::to_string(args.solver.pinv_rank) : std::string("numerical")) << "\n\n"
     << "| features | dims | LASSO acc.1 | LASSO acc.2 | pinv acc.1 | pinv acc.2 |\n|---|---|---|---|---|---|\n";
  for (const PoseFeatureSpec& spec : rows) {
    const double t0 = monotonic_ms();
    Eigen::MatrixXf features;
    std::string error;
    if (!pose::crop_features(data.crops, spec, args.data.threads, &features, &error)) {
      std::fprintf(stderr, "eval-pose: %s\n", error.c_str());
      return;
    }
    const pose::RunResult r = pose::run_src(features, data, train, data.test, args.solver);
    const Accuracies pinv = pose::bootstrap_accuracies(r.truth, r.pinv);
    const Accuracies lasso = args.solver.run_lasso ? pose::bootstrap_accuracies(r.truth, r.lasso) : Accuracies{};
    std::string name = std::string(pose_feature_description(spec.kind)) + (spec.multiscale ? " multiscale" : "");
    md << "| " << name << " | " << pose_feature_dims(spec) << " | " << (args.solver.run_lasso ? cell(lasso) : "- | -")
       << " | " << cell(pinv) << " |\n";
    md.flush();
    const std::string stem = std::string("confusion_") + pose_feature_name(spec);
    write_confusion(args.out, stem + "_pinv", name + " / pinv", r.truth, r.pinv);
    if (args.solver.run_lasso) write_confusion(args.out, stem + "_lasso", name + " / LASSO", r.truth, r.lasso);
    std::fprintf(stderr, "%-28s dims %4d  LASSO %s / %s   pinv %s / %s   (%d atoms, rank %d, %.1f s)\n", name.c_str(),
                 pose_feature_dims(spec), pose::format_interval(lasso.acc1).c_str(),
                 pose::format_interval(lasso.acc2).c_str(), pose::format_interval(pinv.acc1).c_str(),
                 pose::format_interval(pinv.acc2).c_str(), r.atoms, r.rank, (monotonic_ms() - t0) / 1000);
  }
  md << "\n";
}

// Data mixes compared on one feature set (how the shipped mix was chosen).
void compare_mixes(const PoseArgs& args, const PoseData& data, const PoseFeatureSpec& spec, std::ofstream& md) {
  Eigen::MatrixXf features;
  std::string error;
  if (!pose::crop_features(data.crops, spec, args.data.threads, &features, &error)) return;
  md << "## Training mixes — features " << pose_feature_name(spec) << ", test " << data.test_name << "\n\n"
     << "| mix | columns | LASSO acc.1 | LASSO acc.2 | pinv acc.1 | pinv acc.2 |\n|---|---|---|---|---|---|\n";
  for (const std::string& m : args.mixes) {
    // "inria+viper" or "inria+viper/nomirror" or "inria+viper/0" (per-class cap)
    pose::MixOptions mix = args.mix;
    std::string sources = m;
    const std::size_t slash = m.find('/');
    if (slash != std::string::npos) {
      sources = m.substr(0, slash);
      const std::string mod = m.substr(slash + 1);
      if (mod == "nomirror") mix.mirror = false;
      else mix.per_class = std::atoi(mod.c_str());
    }
    if (!pose::parse_mix(sources, &mix)) {
      std::fprintf(stderr, "eval-pose: bad mix %s\n", m.c_str());
      continue;
    }
    const std::vector<std::size_t> train = pose::training_pool(data, mix);
    const pose::RunResult r = pose::run_src(features, data, train, data.test, args.solver);
    const Accuracies pinv = pose::bootstrap_accuracies(r.truth, r.pinv);
    const Accuracies lasso = args.solver.run_lasso ? pose::bootstrap_accuracies(r.truth, r.lasso) : Accuracies{};
    md << "| " << pose::mix_name(mix) << " | " << train.size() << " | "
       << (args.solver.run_lasso ? cell(lasso) : "- | -") << " | " << cell(pinv) << " |\n";
    md.flush();
    std::fprintf(stderr, "mix %-40s LASSO %.2f/%.2f  pinv %.2f/%.2f\n", pose::mix_name(mix).c_str(), lasso.acc1.value,
                 lasso.acc2.value, pinv.acc1.value, pinv.acc2.value);
  }
  md << "\n";
}

// Learning curve (paper Fig. 7a) and VIPeR cross-validation for one feature set.
void curve_and_cv(const PoseArgs& args, const PoseData& data, const PoseFeatureSpec& spec, std::ofstream& md) {
  Eigen::MatrixXf features;
  std::string error;
  if (!pose::crop_features(data.crops, spec, args.data.threads, &features, &error)) return;
  const int sizes[] = {200, 250, 300, 350, 400, 0};
  plot::LineChart chart;
  chart.title = std::string("learning curve, ") + pose_feature_name(spec) + ", test " + data.test_name;
  chart.x_label = "dictionary columns per class (rightmost: all)";
  chart.y_label = "accuracy";
  chart.x_min = 180;
  chart.x_max = 470;
  chart.y_min = 0;
  chart.y_max = 1;
  chart.x_ticks = {200, 250, 300, 350, 400, 450};
  plot::Series l1{"LASSO acc.1", {}, {}}, l2{"LASSO acc.2", {}, {}}, p1{"pinv acc.1", {}, {}}, p2{"pinv acc.2", {}, {}};
  md << "## Learning curve — features " << pose_feature_name(spec) << ", mix " << pose::mix_name(args.mix)
     << " (x = 450 plots 'all')\n\n| per class | columns | LASSO acc.1 | LASSO acc.2 | pinv acc.1 | pinv acc.2 |\n"
        "|---|---|---|---|---|---|\n";
  for (int n : sizes) {
    pose::MixOptions mix = args.mix;
    mix.per_class = n;
    const std::vector<std::size_t> train = pose::training_pool(data, mix);
    const pose::RunResult r = pose::run_src(features, data, train, data.test, args.solver);
    const Accuracies pinv = pose::bootstrap_accuracies(r.truth, r.pinv);
    const Accuracies lasso = args.solver.run_lasso ? pose::bootstrap_accuracies(r.truth, r.lasso) : Accuracies{};
    const double x = n > 0 ? n : 450;
    l1.x.push_back(x), l1.y.push_back(lasso.acc1.value);
    l2.x.push_back(x), l2.y.push_back(lasso.acc2.value);
    p1.x.push_back(x), p1.y.push_back(pinv.acc1.value);
    p2.x.push_back(x), p2.y.push_back(pinv.acc2.value);
    md << "| " << (n > 0 ? std::to_string(n) : std::string("all")) << " | " << train.size() << " | "
       << (args.solver.run_lasso ? cell(lasso) : "- | -") << " | " << cell(pinv) << " |\n";
    md.flush();
    std::fprintf(stderr, "curve %4s: LASSO %.2f/%.2f  pinv %.2f/%.2f\n", n > 0 ? std::to_string(n).c_str() : "all",
                 lasso.acc1.value, lasso.acc2.value, pinv.acc1.value, pinv.acc2.value);
  }
  chart.series = args.solver.run_lasso ? std::vector<plot::Series>{l1, l2, p1, p2} : std::vector<plot::Series>{p1, p2};
  if (!plot::write_line_chart(chart, args.out + "/learning_curve.png", &error))
    std::fprintf(stderr, "%s\n", error.c_str());

  if (!args.mix.viper) return;
  // 5-fold cross-validation on VIPeR: folds by person id; a fold's people (both views and
  // their mirrors) are removed from training; the test set is the fold's original crops.
  constexpr int kFolds = 5;
  std::vector<int> truth, lasso_pred, pinv_pred;
  for (int fold = 0; fold < kFolds; ++fold) {
    std::vector<int> held;
    std::vector<std::size_t> test;
    std::set<int> seen;
    for (std::size_t i = 0; i < data.samples.size(); ++i) {
      const pose::PoseSample& s = data.samples[i];
      if (s.source != pose::PoseSource::kViper || s.group % kFolds != fold) continue;
      if (seen.insert(s.group).second) held.push_back(s.group);
      if (!s.mirrored) test.push_back(i);
    }
    const std::vector<std::size_t> train = pose::training_pool(data, args.mix, held);
    const pose::RunResult r = pose::run_src(features, data, train, test, args.solver);
    truth.insert(truth.end(), r.truth.begin(), r.truth.end());
    pinv_pred.insert(pinv_pred.end(), r.pinv.begin(), r.pinv.end());
    lasso_pred.insert(lasso_pred.end(), r.lasso.begin(), r.lasso.end());
    std::fprintf(stderr, "viper fold %d: %zu test crops, %zu training columns\n", fold, test.size(), train.size());
  }
  const Accuracies pinv = pose::bootstrap_accuracies(truth, pinv_pred);
  const Accuracies lasso = args.solver.run_lasso ? pose::bootstrap_accuracies(truth, lasso_pred) : Accuracies{};
  md << "\n## VIPeR 5-fold cross-validation (people split, both views together) — features " << pose_feature_name(spec)
     << "\n\n| test crops | LASSO acc.1 | LASSO acc.2 | pinv acc.1 | pinv acc.2 |\n"
        "|---|---|---|---|---|\n| "
     << truth.size() << " | " << (args.solver.run_lasso ? cell(lasso) : "- | -") << " | " << cell(pinv) << " |\n\n";
  write_confusion(args.out, "confusion_viper_cv_pinv", "VIPeR CV / pinv", truth, pinv_pred);
  if (args.solver.run_lasso)
    write_confusion(args.out, "confusion_viper_cv_lasso", "VIPeR CV / LASSO", truth, lasso_pred);
}

void montages(const PoseArgs& args, const PoseData& data) {
  // Per source (first 32 crops: geometry) and per source and class (first 16: label meaning).
  std::map<std::string, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < data.samples.size(); ++i) {
    const pose::PoseSample& s = data.samples[i];
    if (s.mirrored) continue;
    auto& all = groups[pose::pose_source_name(s.source)];
    if (all.size() < 32) all.push_back(i);
    auto& cls = groups[std::string(pose::pose_source_name(s.source)) + "_" + pose_class_name(s.label)];
    if (cls.size() < 16) cls.push_back(i);
  }
  for (const auto& [name, idx] : groups) {
    std::string error;
    const std::string png = args.out + "/montage_" + name + ".png";
    if (!pose::write_crop_montage(data.crops, idx, png, &error)) std::fprintf(stderr, "%s\n", error.c_str());
  }
  // Mean crop of every source (all its original crops): where the head and shoulders sit.
  std::map<std::string, std::vector<std::size_t>> by_source;
  for (std::size_t i = 0; i < data.samples.size(); ++i)
    if (!data.samples[i].mirrored) by_source[pose::pose_source_name(data.samples[i].source)].push_back(i);
  for (const auto& [name, idx] : by_source) {
    std::string error;
    if (!pose::write_mean_crop(data.crops, idx, args.out + "/mean_" + name + ".png", &error))
      std::fprintf(stderr, "%s\n", error.c_str());
  }
}

// --pose-model: one blob through the engine on the dev people, annotated boxes and (with
// --detector) the detector's matched boxes; confusion matrices as PNG and text, a summary in
// OUT/pose_model_eval.md.
int eval_blob(const PoseArgs& args) {
  std::vector<pose::PoseSample> people;
  std::string error;
  if (!pose::read_pennfudan_dev_pose(args.data.data_root, 0, &people, &error)) {
    std::fprintf(stderr, "eval-pose: %s\n", error.c_str());
    return 1;
  }
  EngineEval annotated;
  if (!engine_eval(args.pose_model, people, &annotated, &error)) {
    std::fprintf(stderr, "eval-pose: %s\n", error.c_str());
    return 1;
  }
  std::ostringstream md;
  auto row = [&](const std::string& boxes, const EngineEval& e) {
    const Accuracies a = pose::bootstrap_accuracies(e.truth, e.predicted);
    md << "| " << boxes << " | " << e.truth.size() << " | " << cell(a) << " |\n";
    std::fprintf(stderr, "%s: %zu people, acc.1 %s, acc.2 %s\n", boxes.c_str(), e.truth.size(),
                 pose::format_interval(a.acc1).c_str(), pose::format_interval(a.acc2).c_str());
  };
  md << "# " << args.pose_model << " (" << annotated.solver << ", " << annotated.blob_bytes
     << " bytes) on Penn-Fudan dev, through the engine\n\n| boxes | people | acc.1 | acc.2 |\n|---|---|---|---|\n";
  row("annotated", annotated);
  write_confusion(args.out, "confusion_dev_annotated", "dev, annotated boxes", annotated.truth, annotated.predicted);
  if (!args.detector.empty()) {
    pose::BoxOffsets off;
    EngineEval detected;
    if (!engine_eval_on_detections(args.pose_model, args.detector, people, args.det_min_score, &detected, &off,
                                   &error)) {
      std::fprintf(stderr, "eval-pose: %s\n", error.c_str());
      return 1;
    }
    row("detected by " + args.detector, detected);
    write_confusion(args.out, "confusion_dev_detected", "dev, detector boxes", detected.truth, detected.predicted);
    char b[400];
    std::snprintf(b, sizeof(b),
                  "\n%d of %d labelled people matched (IoU > 0.5); matched box against the annotated square, in "
                  "units of its side: dx %.3f ± %.3f, dy %.3f ± %.3f, log(scale) %.3f ± %.3f\n",
                  off.matched, off.people, off.mean_dx, off.sd_dx, off.mean_dy, off.sd_dy, off.mean_log_scale,
                  off.sd_log_scale);
    md << b;
    std::fprintf(stderr, "%s", b);
  }
  const std::string text = md.str();
  if (!pose::write_file_atomically(args.out + "/pose_model_eval.md",
                                   std::vector<std::uint8_t>(text.begin(), text.end()), &error)) {
    std::fprintf(stderr, "eval-pose: %s\n", error.c_str());
    return 1;
  }
  std::printf("%s", text.c_str());
  return 0;
}

constexpr const char* kEvalPoseUsage =
    "usage: ubd-offline eval-pose [options] [--out DIR] [--mixes M1,M2,...] [--curve FEATURE] [--montage]\n"
    "       ubd-offline eval-pose --pose-model POSE.ubm [--detector DETECTOR.ubm] [--out DIR]\n"
    "  Table 1 (all 11 feature rows unless --features), confusion matrices, optional mix\n"
    "  comparison (mix = sources[/nomirror|/N]), learning curve + VIPeR CV (--curve).\n"
    "  --pose-model: that blob through the engine on the dev people, on the annotated boxes and\n"
    "  on the detector's boxes matched to them (IoU > 0.5), with the box offsets measured.\n";

int run_eval_pose(int argc, char** argv) {
  PoseArgs args;
  args.out = "pose_eval";
  const int status = parse_pose_command(argc, argv, kEvalPoseUsage, false, &args);
  if (status >= 0) return status;
  mkdir(args.out.c_str(), 0755);
  if (!args.pose_model.empty()) return eval_blob(args);
  PoseData data;
  std::string error;
  if (!pose::load_pose_data(args.data, &data, &error)) {
    std::fprintf(stderr, "eval-pose: %s\n", error.c_str());
    return 1;
  }
  std::fprintf(stderr, "%zu crops (%zu test)\n", data.samples.size(), data.test.size());
  if (args.montage) montages(args, data);
  std::ofstream md(args.out + "/pose_eval.md", std::ios::app);
  if (!args.mixes.empty()) {
    compare_mixes(args, data,
                  args.features.empty() ? PoseFeatureSpec{PoseFeatureKind::kGreyGmHog, false} : args.features.front(),
                  md);
  } else if (!args.curve.empty()) {
    PoseFeatureSpec spec;
    parse_pose_feature_name(args.curve.c_str(), &spec);
    curve_and_cv(args, data, spec, md);
  } else if (!args.montage) {
    table1(args, data, md);
  }
  std::fprintf(stderr, "results appended to %s/pose_eval.md\n", args.out.c_str());
  return 0;
}

}  // namespace

// Registered by hand: UBD_COMMAND stringifies an identifier, which cannot hold the hyphen.
const int kEvalPoseRegistered = register_command(
    "eval-pose", "pose classifier evaluation: Table 1, confusion matrices, learning curve, VIPeR CV", run_eval_pose);

}  // namespace ubd::cli
