// `ubd-offline sweep-pose`: grid of SRC settings (per-class cap x rank x ridge lambda x decision rule)
// for each feature set, each scored by VIPeR 5-fold cross-validation (by person) and on the
// test people (Penn-Fudan dev). The dictionary SVD is shared by all settings of a split.
// Settings are chosen on the VIPeR column; the dev column only confirms (it is small).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sys/stat.h>

#include "engine/cli/command.h"
#include "models/cli/pose_args.h"
#include "models/pose/src_sweep.h"
#include "platform/clock.h"

namespace ubd::cli {
namespace {

std::string cell(const pose::Accuracies& a) {
  return pose::format_interval(a.acc1) + " | " + pose::format_interval(a.acc2);
}

constexpr const char* kSweepPoseUsage =
    "usage: ubd-offline sweep-pose [options] --features LIST --caps LIST --ranks LIST --ridges LIST --rules LIST\n"
    "  VIPeR 5-fold CV and test-set accuracy of every setting; appends to OUT/sweep.md.\n";

int run_sweep_pose(int argc, char** argv) {
  PoseArgs args;
  args.out = "pose_sweep";
  const int status = parse_pose_command(argc, argv, kSweepPoseUsage, false, &args);
  if (status >= 0) return status;
  if (!args.mix.viper) {
    std::fprintf(stderr, "sweep-pose: the mix must include viper (the cross-validation runs on it)\n");
    return 2;
  }
  const std::vector<int> caps = args.caps.empty() ? std::vector<int>{args.mix.per_class} : args.caps;
  const std::vector<int> ranks = args.ranks.empty() ? std::vector<int>{args.solver.pinv_rank} : args.ranks;
  const std::vector<double> ridges = args.ridges.empty() ? std::vector<double>{args.solver.ridge} : args.ridges;
  const std::vector<PoseDecision> rules = args.rules.empty() ? std::vector<PoseDecision>{args.solver.decision}
                                                             : args.rules;
  const std::vector<PoseFeatureSpec> specs = args.features.empty()
                                                 ? std::vector<PoseFeatureSpec>{{PoseFeatureKind::kGmHog, true}}
                                                 : args.features;
  std::vector<pose::SweepSetting> settings;
  for (int rank : ranks)
    for (double ridge : ridges)
      for (PoseDecision rule : rules) settings.push_back({rank, ridge, rule});

  mkdir(args.out.c_str(), 0755);
  pose::PoseData data;
  std::string error;
  if (!pose::load_pose_data(args.data, &data, &error)) {
    std::fprintf(stderr, "sweep-pose: %s\n", error.c_str());
    return 1;
  }
  std::ofstream md(args.out + "/sweep.md", std::ios::app);
  for (const PoseFeatureSpec& spec : specs) {
    Eigen::MatrixXf features;
    if (!pose::crop_features(data.crops, spec, args.data.threads, &features, &error)) {
      std::fprintf(stderr, "sweep-pose: %s\n", error.c_str());
      return 1;
    }
    std::string sources = pose::mix_name(args.mix);
    sources = sources.substr(0, sources.find(','));  // the cap is a column of the table
    md << "## Sweep — features " << pose_feature_name(spec) << " (" << pose_feature_dims(spec) << " dims), mix "
       << sources << (args.solver.mirror_test ? ", mirror averaging" : "") << ", seed " << args.mix.seed
       << (args.bag > 1 ? ", bagged over " + std::to_string(args.bag) + " seeds" : std::string())
       << "\n\n| cap | rank | ridge | rule | VIPeR CV acc.1 | VIPeR CV acc.2 | " << data.test_name << " acc.1 | "
       << data.test_name << " acc.2 |\n|---|---|---|---|---|---|---|---|\n";
    for (int cap : caps) {
      const double t0 = monotonic_ms();
      pose::MixOptions mix = args.mix;
      mix.per_class = cap;
      // --bag K: K dictionaries sampled with seeds seed..seed+K-1, their scores summed.
      std::vector<pose::SweepResult> cv_runs, dev_runs;
      for (int b = 0; b < std::max(1, args.bag); ++b) {
        mix.seed = args.mix.seed + static_cast<unsigned>(b);
        cv_runs.push_back(
            pose::sweep_src(features, data, pose::viper_cv_splits(data, mix), settings, args.solver.mirror_test));
        dev_runs.push_back(pose::sweep_src(features, data,
                                           {pose::SweepSplit{pose::training_pool(data, mix), data.test}}, settings,
                                           args.solver.mirror_test));
      }
      const pose::SweepResult cv = pose::sum_sweeps(cv_runs), dev = pose::sum_sweeps(dev_runs);
      for (std::size_t i = 0; i < settings.size(); ++i) {
        const pose::Accuracies a = pose::bootstrap_accuracies(cv.truth, cv.predicted[i]);
        const pose::Accuracies b = pose::bootstrap_accuracies(dev.truth, dev.predicted[i]);
        const pose::SweepSetting& s = settings[i];
        md << "| " << cap << " | " << s.rank << " | " << s.ridge << " | " << pose_decision_name(s.rule) << " | "
           << cell(a) << " | " << cell(b) << " |\n";
        std::fprintf(stderr, "%-5s cap %4d rank %4d ridge %-7g %-13s  viper %.3f / %.3f   dev %.3f / %.3f\n",
                     pose_feature_name(spec), cap, s.rank, s.ridge, pose_decision_name(s.rule), a.acc1.value,
                     a.acc2.value, b.acc1.value, b.acc2.value);
      }
      md.flush();
      std::fprintf(stderr, "cap %d: %.1f s\n", cap, (monotonic_ms() - t0) / 1000);
    }
    md << "\n";
  }
  return 0;
}

}  // namespace

// Registered by hand: UBD_COMMAND stringifies an identifier, which cannot hold the hyphen.
const int kSweepPoseRegistered = register_command(
    "sweep-pose", "pose classifier settings grid: VIPeR cross-validation and test accuracy per setting",
    run_sweep_pose);

}  // namespace ubd::cli
