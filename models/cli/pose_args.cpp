#include "models/cli/pose_args.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace ubd::cli {
namespace {

bool parse_feature_list(const std::string& text, std::vector<PoseFeatureSpec>* out) {
  out->clear();
  std::stringstream ss(text);
  std::string name;
  while (std::getline(ss, name, ',')) {
    PoseFeatureSpec s;
    if (!parse_pose_feature_name(name.c_str(), &s)) return false;
    out->push_back(s);
  }
  return !out->empty();
}

}  // namespace

void print_pose_options() {
  std::printf(
      "  --data DIR         data/ directory with pose/, inria_pos/, viper/, mit_pos/, pennfudan/ (../shared/data)\n"
      "  --tud ROOT         use TUD Multiview Pedestrians instead: train+validate for training, test for testing\n"
      "  --tud-map LIST     our classes for TUD ids 1..8 (default E,NE,N,NW,W,SW,S,SE)\n"
      "  --mix LIST         training sources joined by '+': inria, viper, mit (default inria+viper)\n"
      "  --no-mirror        do not add mirrored crops\n"
      "  --per-class N      dictionary columns per class at most, 0 = all (default 400)\n"
      "  --features LIST    comma-separated: hog, a, b, c, d, ms-a, ms-b, ms-c, ms-d\n"
      "  --lambda L         LASSO weight for the homotopy solver (default 0.01)\n"
      "  --max-active K     homotopy stops at K nonzeros (default 150)\n"
      "  --rank R           keep R singular values in the pseudoinverse, 0 = numerical rank (default 0)\n"
      "  --jitter K         add K copies of every training crop with the box shifted/scaled a little\n"
      "  --train-geometry S,DX,DY  scale training squares by S about their centre, shift by DX,DY x side\n"
      "  --test-geometry S,DX,DY   the same for the test boxes (robustness to box placement)\n"
      "  --test-via PX       crop test boxes at most at PX px first, then resample to 64 (resolution check)\n"
      "  --mirror-test      also classify the flipped crop and add the mirrored class scores\n"
      "  --center           subtract the training mean from every feature vector (stored in the blob)\n"
      "  --power P          signed power of every feature value first, e.g. 0.5 (default 1)\n"
      "  --no-lasso         pseudoinverse only\n"
      "  --luv-weight W     weight of the LUV block of the +luv feature sets (default 1)\n"
      "  --ridge L          ridge (collaborative representation) lambda instead of the pseudoinverse's 1/s\n"
      "  --decision RULE    share, balanced, residual, residual-norm (engine/pose/src_scores.h; default share)\n"
      "  --ranks/--ridges/--rules/--caps LIST   sweep-pose grids (comma-separated)\n"
      "  --bag K            sweep-pose: sum the scores of K dictionaries drawn with seeds S..S+K-1\n"
      "  --threads N        worker threads (default 2)\n"
      "  --seed S           seed of the per-class sampling (default 1)\n");
}

bool parse_pose_args(int argc, char** argv, PoseArgs* a) {
  float luv_weight = kPoseDefaultLuvWeight;
  for (int i = 1; i < argc; ++i) {
    const std::string opt = argv[i];
    auto value = [&](const char** out) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s: missing value for %s\n", argv[0], opt.c_str());
        return false;
      }
      *out = argv[++i];
      return true;
    };
    const char* v = nullptr;
    if (opt == "--help" || opt == "-h") {
      a->help = true;
    } else if (opt == "--data") {
      if (!value(&v)) return false;
      a->data.data_root = v;
    } else if (opt == "--tud") {
      if (!value(&v)) return false;
      a->data.tud_root = v;
    } else if (opt == "--tud-map") {
      if (!value(&v)) return false;
      if (!pose::parse_tud_class_map(v, &a->data.tud_map)) {
        std::fprintf(stderr, "%s: --tud-map needs 8 class names, got '%s'\n", argv[0], v);
        return false;
      }
    } else if (opt == "--mix") {
      if (!value(&v)) return false;
      const bool mirror = a->mix.mirror;
      if (!pose::parse_mix(v, &a->mix)) {
        std::fprintf(stderr, "%s: unknown mix '%s'\n", argv[0], v);
        return false;
      }
      a->mix.mirror = mirror;
    } else if (opt == "--mixes") {
      if (!value(&v)) return false;
      std::stringstream ss(v);
      std::string m;
      while (std::getline(ss, m, ',')) a->mixes.push_back(m);
    } else if (opt == "--no-mirror") {
      a->mix.mirror = false;
    } else if (opt == "--per-class") {
      if (!value(&v)) return false;
      a->mix.per_class = std::atoi(v);
    } else if (opt == "--features") {
      if (!value(&v)) return false;
      if (!parse_feature_list(v, &a->features)) {
        std::fprintf(stderr, "%s: bad feature list '%s'\n", argv[0], v);
        return false;
      }
    } else if (opt == "--lambda") {
      if (!value(&v)) return false;
      a->solver.lasso.lambda = std::atof(v);
    } else if (opt == "--max-active") {
      if (!value(&v)) return false;
      a->solver.lasso.max_active = std::atoi(v);
    } else if (opt == "--rank") {
      if (!value(&v)) return false;
      a->solver.pinv_rank = std::atoi(v);
    } else if (opt == "--jitter") {
      if (!value(&v)) return false;
      a->data.jitter = std::max(0, std::atoi(v));
    } else if (opt == "--train-geometry" || opt == "--test-geometry") {
      if (!value(&v)) return false;
      const bool train = opt == "--train-geometry";
      float* g[3] = {train ? &a->data.train_scale : &a->data.test_scale, train ? &a->data.train_dx : &a->data.test_dx,
                     train ? &a->data.train_dy : &a->data.test_dy};
      if (std::sscanf(v, "%f,%f,%f", g[0], g[1], g[2]) != 3 || !(*g[0] > 0.25f && *g[0] < 4.0f)) {
        std::fprintf(stderr, "%s: %s needs S,DX,DY with 0.25 < S < 4, got '%s'\n", argv[0], opt.c_str(), v);
        return false;
      }
    } else if (opt == "--test-via") {
      if (!value(&v)) return false;
      a->data.test_via_px = std::max(0, std::atoi(v));
    } else if (opt == "--mirror-test") {
      a->solver.mirror_test = true;
    } else if (opt == "--center") {
      a->solver.center = true;
    } else if (opt == "--power") {
      if (!value(&v)) return false;
      a->solver.power = static_cast<float>(std::atof(v));
    } else if (opt == "--no-lasso") {
      a->solver.run_lasso = false;
    } else if (opt == "--threads") {
      if (!value(&v)) return false;
      a->solver.threads = a->data.threads = std::max(1, std::atoi(v));
    } else if (opt == "--seed") {
      if (!value(&v)) return false;
      a->mix.seed = static_cast<unsigned>(std::strtoul(v, nullptr, 10));
    } else if (opt == "--out") {
      if (!value(&v)) return false;
      a->out = v;
    } else if (opt == "--curve") {
      if (!value(&v)) return false;
      a->curve = v;
      PoseFeatureSpec s;
      if (!parse_pose_feature_name(v, &s)) {
        std::fprintf(stderr, "%s: unknown feature set '%s'\n", argv[0], v);
        return false;
      }
    } else if (opt == "--luv-weight") {
      if (!value(&v)) return false;
      luv_weight = static_cast<float>(std::atof(v));
      if (!(luv_weight > 0 && luv_weight < 1e6f)) {
        std::fprintf(stderr, "%s: --luv-weight must be in (0, 1e6), got '%s'\n", argv[0], v);
        return false;
      }
    } else if (opt == "--bag") {
      if (!value(&v)) return false;
      a->bag = std::max(1, std::atoi(v));
    } else if (opt == "--ridge") {
      if (!value(&v)) return false;
      a->solver.ridge = std::atof(v);
    } else if (opt == "--decision") {
      if (!value(&v)) return false;
      if (!parse_pose_decision(v, &a->solver.decision)) {
        std::fprintf(stderr, "%s: unknown decision rule '%s'\n", argv[0], v);
        return false;
      }
    } else if (opt == "--ranks" || opt == "--caps" || opt == "--ridges" || opt == "--rules") {
      if (!value(&v)) return false;
      std::stringstream ss(v);
      std::string item;
      while (std::getline(ss, item, ',')) {
        if (opt == "--ranks") a->ranks.push_back(std::atoi(item.c_str()));
        else if (opt == "--caps") a->caps.push_back(std::atoi(item.c_str()));
        else if (opt == "--ridges") a->ridges.push_back(std::atof(item.c_str()));
        else {
          PoseDecision d;
          if (!parse_pose_decision(item.c_str(), &d)) {
            std::fprintf(stderr, "%s: unknown decision rule '%s'\n", argv[0], item.c_str());
            return false;
          }
          a->rules.push_back(d);
        }
      }
    } else if (opt == "--montage") {
      a->montage = true;
    } else {
      std::fprintf(stderr, "%s: unknown option %s\n", argv[0], opt.c_str());
      return false;
    }
  }
  for (PoseFeatureSpec& f : a->features)
    if (f.luv()) f.luv_weight = luv_weight;
  return true;
}

}  // namespace ubd::cli
