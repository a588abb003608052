// `ubd-offline train-pose`: builds the SRC dictionary from the chosen data mix, factors its
// pseudoinverse and exports the pose blob; then loads that blob with the engine and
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
#include "models/pose/pose_blob_export.h"
#include "platform/arena.h"
#include "platform/clock.h"

namespace ubd::cli {
namespace {

int run_train_pose(int argc, char** argv) {
  PoseArgs args;
  if (!parse_pose_args(argc, argv, &args)) return 2;
  if (args.help || args.out.empty()) {
    std::printf("usage: ubd-offline train-pose --out POSE.ubm [--features ms-a] [options]\n"
                "  Trains the pose classifier (SRC, pseudoinverse at run time), writes the blob and\n"
                "  reports its accuracy on the test people through the engine.\n");
    print_pose_options();
    return args.help ? 0 : 2;
  }
  if (args.solver.center || args.solver.power != 1.0f) {
    std::fprintf(stderr, "train-pose: --center / --power are evaluation options; pose blobs (version 1) store neither\n");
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
  const std::vector<std::size_t> train = pose::training_pool(data, args.mix);
  const pose::Dictionary dict = pose::build_dictionary(features, data.labels, train);
  const pose::PinvFactors factors =
      pose::src_factors(pose::dictionary_svd(dict), args.solver.pinv_rank, args.solver.ridge);
  // Complete or absent (engine/cli/output_file.h): an earlier blob stays until the new one is whole.
  const std::vector<std::uint8_t> blob_bytes =
      pose::pose_blob_bytes(spec, dict, factors, args.solver.mirror_test, args.solver.decision);
  if (!ubd::cli::write_file_atomically(args.out, std::string(blob_bytes.begin(), blob_bytes.end()), &error)) {
    std::fprintf(stderr, "train-pose: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s: features %s (%d dims), %d atoms (", args.out.c_str(), pose_feature_name(spec),
              pose_feature_dims(spec), dict.size());
  for (int k = 0; k < kPoseClassCount; ++k)
    std::printf("%s%s %d", k ? ", " : "", pose_class_name(k), dict.ranges[k + 1] - dict.ranges[k]);
  std::printf("), rank %d, ridge %g, decision %s, mix %s%s\n", factors.rank(), factors.ridge,
              pose_decision_name(args.solver.decision), pose::mix_name(args.mix).c_str(),
              args.solver.mirror_test ? ", mirror-averaged" : "");

  // Reload through the engine and classify the test people from their images.
  std::ifstream in(args.out, std::ios::binary);
  const std::vector<char> blob((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  PoseModel model;
  if (model.open(blob.data(), blob.size()) != Status::kOk) {
    std::fprintf(stderr, "train-pose: the engine rejects the blob just written: %s\n", model.error());
    return 1;
  }
  std::vector<std::uint8_t> arena_buf(PoseClassifier::arena_bytes(model));
  Arena arena(arena_buf.data(), arena_buf.size());
  PoseClassifier classifier;
  if (classifier.init(model, arena) != Status::kOk) {
    std::fprintf(stderr, "train-pose: classifier init failed\n");
    return 1;
  }
  std::vector<int> truth, predicted;
  double ms = 0;
  for (std::size_t i : data.test) {
    const pose::PoseSample& s = data.samples[i];
    const cv::Mat img = cv::imread(s.image, cv::IMREAD_COLOR);
    if (img.empty()) {
      std::fprintf(stderr, "train-pose: cannot decode %s\n", s.image.c_str());
      return 1;
    }
    const ImageView view{img.data, img.cols, img.rows, static_cast<std::ptrdiff_t>(img.step[0]), PixelFormat::kBgr8};
    PoseResult r;
    const double t0 = monotonic_ms();
    const Status st = classifier.classify(view, s.box, &r);
    ms += monotonic_ms() - t0;
    if (st != Status::kOk) {
      std::fprintf(stderr, "train-pose: %s: %s\n", s.image.c_str(), status_message(st));
      return 1;
    }
    truth.push_back(s.label);
    predicted.push_back(static_cast<int>(r.label));
  }
  const pose::Accuracies acc = pose::bootstrap_accuracies(truth, predicted);
  std::printf("%s (%d people), engine path: acc.1 %s, acc.2 %s; %.3f ms per person; blob %zu bytes\n",
              data.test_name.c_str(), acc.count, pose::format_interval(acc.acc1).c_str(),
              pose::format_interval(acc.acc2).c_str(), truth.empty() ? 0.0 : ms / truth.size(), blob.size());
  std::printf("%s", pose::confusion_text(pose::confusion_matrix(truth, predicted)).c_str());
  return 0;
}

}  // namespace

// Registered by hand: UBD_COMMAND stringifies an identifier, which cannot hold the hyphen.
const int kTrainPoseRegistered = register_command(
    "train-pose", "train the pose classifier (SRC dictionary) and export the pose blob", run_train_pose);

}  // namespace ubd::cli
