// Command-line options shared by `ubd-offline train-pose` and `ubd-offline eval-pose`.
#pragma once

#include <string>
#include <vector>

#include "models/pose/pose_experiment.h"

namespace ubd::cli {

struct PoseArgs {
  pose::DataOptions data;
  pose::MixOptions mix;
  pose::SolverOptions solver;
  std::vector<PoseFeatureSpec> features;
  std::string out;                 // train-pose: blob path; eval-pose: output directory
  std::vector<std::string> mixes;  // eval-pose --mixes
  std::string curve;               // eval-pose --curve FEATURE
  bool montage = false;
  // sweep-pose grids (empty: the single value of --rank / --ridge / --decision / --per-class)
  std::vector<int> ranks, caps;
  std::vector<double> ridges;
  std::vector<PoseDecision> rules;
  int bag = 1;  // sweep-pose --bag K: sum the scores of K dictionaries (seeds seed..seed+K-1)
  // cv-pose / eval-pose
  std::vector<std::string> classifiers;  // pinv, lasso, linear
  std::vector<double> lambdas;           // linear: relative ridge lambdas
  int seeds = 5, folds = 5;
  std::string detector;  // detector blob: also score on its matched dev boxes
  float det_min_score = -1e30f;
  bool curve_sources = false;  // learning curve over the amount of each source
  std::string pose_model;      // eval-pose: evaluate this blob through the engine
  bool help = false;
};

// Parses argv[1..]; prints the problem and returns false on a bad option (an option without
// its value exits 2 at once, as in every command: engine/cli/option_reader.h).
bool parse_pose_args(int argc, char** argv, PoseArgs* args);
void print_pose_options();
// The start of every pose command: parses argv into `args` (holding the command's defaults);
// on --help, or without --out when `out_required`, prints `usage` and the shared options.
// Returns -1 to go on, else the exit status (0 after --help, 2 on a bad or missing option).
int parse_pose_command(int argc, char** argv, const char* usage, bool out_required, PoseArgs* args);

}  // namespace ubd::cli
