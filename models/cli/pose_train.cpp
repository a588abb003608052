// `ubd-offline train-pose`: builds the SRC dictionary from the chosen data mix and factors its
// pseudoinverse, or trains the class-balanced linear model, and exports the pose blob; then
// loads that blob with the engine and
// classifies every test person from the original images through the run-time path
// (PoseModel + PoseClassifier), so the reported accuracy is the shipped model's.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>

#include <opencv2/imgcodecs.hpp>

#include "engine/cli/command.h"
#include "engine/cli/output_file.h"
#include "engine/pose/pose_classifier.h"
#include "models/cli/pose_args.h"
#include "models/cli/pose_engine_eval.h"
#include "models/pose/linear_classifier.h"
#include "models/pose/pose_blob_export.h"
#include "models/pose/pose_detected.h"
#include "platform/arena.h"
#include "platform/clock.h"

namespace ubd::cli {
namespace {

constexpr const char* kTrainPoseUsage =
    "usage: ubd-offline train-pose --out POSE.ubm [--features ms-a] [--classifier pinv|linear] [options]\n"
    "  Trains the pose classifier (SRC with the pseudoinverse at run time, or the class-balanced\n"
    "  linear model), writes the blob and reports its accuracy on the test people through the\n"
    "  engine (--detector BLOB: also on that detector's matched boxes).\n";

int run_train_pose(int argc, char** argv) {
  PoseArgs args;
  const int status = parse_pose_command(argc, argv, kTrainPoseUsage, true, &args);
  if (status >= 0) return status;
  if (args.solver.center || args.solver.power != 1.0f) {
    std::fprintf(stderr,
                 "train-pose: --center / --power are evaluation options; pose blobs (version 1) store neither\n");
    return 2;
  }
  // Default: the shipped model's features (models/shipped/pose.md).
  const PoseFeatureSpec spec = args.features.empty() ? PoseFeatureSpec{PoseFeatureKind::kGmHog, true}
                                                     : args.features.front();
  pose::PoseData data;
  std::string error;
  if (!pose::load_pose_data(args.data, &data, &error)) {
    std::fprintf(stderr, "train-pose: %s\n", error.c_str());
    return 1;
  }
  Eigen::MatrixXf features;
  if (!pose::crop_features(data.crops, spec, args.data.threads, &features, &error)) {
    std::fprintf(stderr, "train-pose: %s\n", error.c_str());
    return 1;
  }
  const bool linear = !args.classifiers.empty() && args.classifiers.front() == "linear";
  std::vector<std::uint8_t> bytes;
  if (linear) {
    // Every training crop, class-balanced by weight (models/pose/linear_classifier.h).
    pose::MixOptions all = args.mix;
    all.per_class = 0;
    const std::vector<std::size_t> train = pose::training_pool(data, all);
    const double lambda = args.lambdas.empty() ? 0.1 : args.lambdas.front();
    const pose::LinearModel m = pose::train_balanced_ridge(features, data.labels, train, {lambda}).front();
    bytes = pose::pose_linear_blob_bytes(spec, m, args.solver.mirror_test);
    std::printf("features %s (%d dims), linear balanced ridge, lambda %g, %zu training crops, mix %s%s\n",
                pose_feature_name(spec), pose_feature_dims(spec), lambda, train.size(), pose::mix_name(all).c_str(),
                args.solver.mirror_test ? ", mirror-averaged" : "");
  } else {
    const std::vector<std::size_t> train = pose::training_pool(data, args.mix);
    const pose::Dictionary dict = pose::build_dictionary(features, data.labels, train);
    const pose::PinvFactors factors = pose::src_factors(pose::dictionary_svd(dict), args.solver.pinv_rank,
                                                        args.solver.ridge);
    bytes = pose::pose_blob_bytes(spec, dict, factors, args.solver.mirror_test, args.solver.decision);
    std::printf("features %s (%d dims), SRC, %d atoms (", pose_feature_name(spec), pose_feature_dims(spec),
                dict.size());
    for (int k = 0; k < kPoseClassCount; ++k)
      std::printf("%s%s %d", k ? ", " : "", pose_class_name(k), dict.ranges[k + 1] - dict.ranges[k]);
    std::printf("), rank %d, ridge %g, decision %s, mix %s%s\n", factors.rank(), factors.ridge,
                pose_decision_name(args.solver.decision), pose::mix_name(args.mix).c_str(),
                args.solver.mirror_test ? ", mirror-averaged" : "");
  }
  // Written under a temporary name and checked by the engine before it replaces args.out.
  const std::string tmp = args.out + ".new";
  if (!pose::write_file_atomically(tmp, bytes, &error)) {
    std::fprintf(stderr, "train-pose: %s\n", error.c_str());
    return 1;
  }
  std::vector<pose::PoseSample> people;
  for (std::size_t i : data.test) people.push_back(data.samples[i]);
  EngineEval ev;
  if (!engine_eval(tmp, people, &ev, &error)) {
    std::remove(tmp.c_str());
    std::fprintf(stderr, "train-pose: %s\n", error.c_str());
    return 1;
  }
  if (std::rename(tmp.c_str(), args.out.c_str()) != 0) {
    std::remove(tmp.c_str());
    std::fprintf(stderr, "train-pose: cannot rename %s to %s\n", tmp.c_str(), args.out.c_str());
    return 1;
  }
  const pose::Accuracies acc = pose::bootstrap_accuracies(ev.truth, ev.predicted);
  std::printf("wrote %s (%s, %zu bytes)\n%s (%d people), engine path: acc.1 %s, acc.2 %s; %.3f ms per person\n",
              args.out.c_str(), ev.solver.c_str(), ev.blob_bytes, data.test_name.c_str(), acc.count,
              pose::format_interval(acc.acc1).c_str(), pose::format_interval(acc.acc2).c_str(), ev.ms_per_person);
  std::printf("%s", pose::confusion_text(pose::confusion_matrix(ev.truth, ev.predicted)).c_str());
  if (!args.detector.empty()) {
    pose::BoxOffsets off;
    EngineEval dv;
    if (!engine_eval_on_detections(args.out, args.detector, people, args.det_min_score, &dv, &off, &error)) {
      std::fprintf(stderr, "train-pose: %s\n", error.c_str());
      return 1;
    }
    const pose::Accuracies da = pose::bootstrap_accuracies(dv.truth, dv.predicted);
    std::printf("detector %s: %d of %d people matched; on their boxes acc.1 %s, acc.2 %s\n", args.detector.c_str(),
                off.matched, off.people, pose::format_interval(da.acc1).c_str(),
                pose::format_interval(da.acc2).c_str());
  }
  return 0;
}

}  // namespace

// Registered by hand: UBD_COMMAND stringifies an identifier, which cannot hold the hyphen.
const int kTrainPoseRegistered = register_command(
    "train-pose", "train the pose classifier (SRC dictionary) and export the pose blob", run_train_pose);

}  // namespace ubd::cli
