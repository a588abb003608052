// Direct backward pruning (CascadeRule::kTight): `ubd-offline tighten-cascade` on a tiny blob
// trained here raises stage thresholds only, the kept positives all survive, every byte but
// the thresholds and the CRC stays, the result does not depend on the thread count, and bad
// input gets a one-line error naming the file. The trainer's --cascade tight and --cascade-reject
// give the same thresholds as the tool applied to its default blob.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/detect/cascade_model.h"
#include "models/format/bundle_blob.h"
#include "models/format/detector_blob.h"
#include "models/trainer/blob_cascade.h"
#include "models/trainer/tighten_folds.h"
#include "models/trainer/trainer.h"
#include "models/trainer/training_positives.h"
#include "tests/support/built_commands.h"
#include "tests/support/test_data.h"
#include "tests/support/trainer_inputs.h"
#include "tests/support/temp_path.h"

namespace ubd::train {
namespace {

using test::slurp;

std::vector<std::uint8_t> bytes_of(const std::string& p) {
  const std::string s = slurp(p);
  return std::vector<std::uint8_t>(s.begin(), s.end());
}

void write_bytes(const std::string& p, const std::vector<std::uint8_t>& b) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<long>(b.size()));
}

std::string offline_binary() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  const std::string self(buf, static_cast<std::size_t>(n));
  return self.substr(0, self.find_last_of('/')) + "/../bin/ubd-offline";
}

std::vector<float> stage_thresholds(const std::vector<std::uint8_t>& blob) {
  CascadeModel m;
  std::vector<std::uint8_t> copy(blob);
  EXPECT_EQ(m.open(copy.data(), copy.size()), Status::kOk) << m.error();
  if (!m.valid()) return {};
  return std::vector<float>(m.stage_thresholds(), m.stage_thresholds() + m.tree_count());
}

// Noise crops of the INRIA crop size, edge cuts on: the positives' recomputation must follow the
// trainer's seeded cuts to match it.
TrainerConfig tiny_config(const std::string& pos, const std::string& neg) {
  TrainerConfig c = test::small_trainer_config(pos, neg);
  c.rounds = {12};  // one round: the tight run's trees are then the toolbox run's
  c.edge_cut_fraction = 0.3;
  c.seed = 3;
  return c;
}

class TightenCascade : public ::testing::Test {
 protected:
  void SetUp() override {
    tool_ = offline_binary();
    if (access(tool_.c_str(), X_OK) != 0) GTEST_SKIP() << "ubd-offline not built at " << tool_;
    pos_ = test::image_folder("ubd_tighten_pos", 12, 96, 160,
                              [](int w, int h, int i) { return test::noise_image(w, h, 100 + i); });
    neg_ = test::image_folder("ubd_tighten_neg", 4, 160, 160,
                              [](int w, int h, int i) { return test::noise_image(w, h, 900 + i); });
    dir_ = test::temp_path("tighten");
    std::system(("rm -rf " + dir_ + " && mkdir -p " + dir_).c_str());
    DetectorModelData model;
    std::string err;
    ASSERT_TRUE(train_detector(tiny_config(pos_, neg_), &model, &report_, &err)) << err;
    blob_ = build_detector_blob(model, &err);
    ASSERT_FALSE(blob_.empty()) << err;
    model_ = dir_ + "/tiny.ubm";
    write_bytes(model_, blob_);
  }

  int run(const std::string& args, std::string* out, std::string* err) const {
    return test::run_shell(tool_ + " tighten-cascade " + args, dir_ + "/run", out, err);
  }
  std::string positives_args() const { return "--shape upperbody --pos " + pos_ + " --edge-cut 0.3 --seed 3"; }

  std::string tool_, pos_, neg_, dir_, model_;
  TrainReport report_;
  std::vector<std::uint8_t> blob_;
};

TEST_F(TightenCascade, RaisesThresholdsOnlyAndKeepsTheKeptPositives) {
  std::string out, err;
  const std::string tight_path = dir_ + "/tight.ubm";
  ASSERT_EQ(
      run("--model " + model_ + " " + positives_args() + " --keep 0.9 --threads 1 --out " + tight_path, &out, &err), 0)
      << err;
  const std::vector<std::uint8_t> tight = bytes_of(tight_path);
  ASSERT_EQ(tight.size(), blob_.size());
  const std::vector<float> before = stage_thresholds(blob_), after = stage_thresholds(tight);
  ASSERT_EQ(before.size(), 12u);
  ASSERT_EQ(after.size(), before.size());
  int raised = 0;
  for (std::size_t t = 0; t < before.size(); ++t) {
    EXPECT_GE(after[t], before[t]) << "stage " << t;
    raised += after[t] > before[t];
  }
  EXPECT_GT(raised, 0) << "keeping 90% of the positives must raise some stage";

  // Every byte but the thresholds and the CRC field is the input's.
  CascadeModel view;
  std::vector<std::uint8_t> copy(blob_);
  ASSERT_EQ(view.open(copy.data(), copy.size()), Status::kOk);
  const std::size_t first = static_cast<std::size_t>(reinterpret_cast<const std::uint8_t*>(view.stage_thresholds()) -
                                                     copy.data());
  const std::size_t last = first + before.size() * sizeof(float);
  const std::size_t crc = offsetof(blob::BlobHeader, payload_crc32);
  for (std::size_t i = 0; i < tight.size(); ++i)
    if ((i < first || i >= last) && (i < crc || i >= crc + 4)) {
      ASSERT_EQ(tight[i], blob_[i]) << "byte " << i;
    }

  // The positives, recomputed as the trainer made them: the blob rejects exactly the share the
  // training run reported, and the tightened blob keeps the 90% with the highest scores.
  TrainerConfig cfg = tiny_config(pos_, neg_);
  cfg.geometry = window_geometry(cfg.shape);
  TrainingPositives positives;
  std::string e;
  ASSERT_TRUE(collect_training_positives(cfg, &positives, &e)) << e;
  std::vector<float> xp;
  const FeatureSetup setup{cfg.channels, detector_pyramid(cfg.geometry), cfg.geometry};
  ASSERT_TRUE(compute_window_features(positives.images, positives.jobs, setup, 1, "positives", &xp, &e)) << e;
  const BlobCascadeTraces traces(view, cfg.geometry, xp);
  ASSERT_EQ(traces.samples(), static_cast<std::size_t>(report_.positives));
  const CascadeCost old_cost = cascade_cost(traces, before, 1), new_cost = cascade_cost(traces, after, 1);
  EXPECT_DOUBLE_EQ(static_cast<double>(old_cost.rejected) / static_cast<double>(old_cost.samples),
                   report_.positive_rejection);
  const std::size_t passing = old_cost.samples - old_cost.rejected;
  const std::size_t kept = static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(passing)));
  EXPECT_GE(new_cost.samples - new_cost.rejected, kept);
  EXPECT_LT(new_cost.samples - new_cost.rejected, passing) << "the lowest-scoring positives are let go";
  std::vector<float> library;
  const TightenResult r = tighten_stage_thresholds(traces, before, 0.9, 1, &library);
  EXPECT_EQ(library, after) << "the command writes the library's thresholds";
  EXPECT_EQ(r.passing, passing);
  EXPECT_GE(r.kept, kept);
}

TEST_F(TightenCascade, KeepOneLosesNoPositiveAndTheThreadCountDoesNotMatter) {
  std::string out, err;
  const std::string one = dir_ + "/t1.ubm", two = dir_ + "/t2.ubm";
  ASSERT_EQ(run("--model " + model_ + " " + positives_args() + " --keep 1 --threads 1 --out " + one, &out, &err), 0)
      << err;
  EXPECT_NE(out.find("rejects "), std::string::npos) << out;
  ASSERT_EQ(run("--model " + model_ + " " + positives_args() + " --keep 1 --threads 2 --out " + two, &out, &err), 0)
      << err;
  EXPECT_EQ(bytes_of(one), bytes_of(two));
  // Same share of the training positives rejected before and after (printed by the command).
  const std::string before = "the blob rejects ";
  const std::size_t b = out.find(before), a = out.find("; rejects ");
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(a, std::string::npos);
  const double rej_before = std::atof(out.c_str() + b + before.size());
  const double rej_after = std::atof(out.c_str() + a + std::strlen("; rejects "));
  EXPECT_DOUBLE_EQ(rej_before, rej_after) << out;
}

TEST_F(TightenCascade, ToolboxRuleWithTheTrainersFractionGivesTheBlobBack) {
  std::string out, err;
  const std::string same = dir_ + "/same.ubm", looser = dir_ + "/looser.ubm";
  ASSERT_EQ(
      run("--model " + model_ + " " + positives_args() + " --rule toolbox --reject 0.01 --out " + same, &out, &err), 0)
      << err;
  EXPECT_EQ(bytes_of(same), blob_) << "the trainer's own calibration, re-derived from the recomputed positives";
  ASSERT_EQ(
      run("--model " + model_ + " " + positives_args() + " --rule toolbox --reject 0.2 --out " + looser, &out, &err), 0)
      << err;
  const std::vector<float> before = stage_thresholds(blob_), after = stage_thresholds(bytes_of(looser));
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t t = 0; t < before.size(); ++t) {
    EXPECT_GE(after[t], before[t]) << "rejecting more positives never lowers a stage";
    EXPECT_LE(after[t], -1.f) << "and never raises one above the toolbox's -1";
  }
}

TEST_F(TightenCascade, TwoFoldTableAndNegativeCost) {
  std::string out, err;
  const std::string png = dir_ + "/cv.png";
  ASSERT_EQ(run("--model " + model_ + " " + positives_args() + " --neg " + neg_ +
                    " --neg-windows 200 --cv 0.9,1 --plot " + png + " --threads 2",
                &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("| 0.9 |"), std::string::npos) << out;
  EXPECT_NE(out.find("| 1 |"), std::string::npos) << out;
  EXPECT_NE(out.find("| blob |"), std::string::npos) << out;
  EXPECT_FALSE(slurp(png).empty());
  EXPECT_NE(err.find("positive windows"), std::string::npos) << "progress on stderr";
}

TEST_F(TightenCascade, TrainerRulesEqualTheToolOnItsBlob) {
  TrainerConfig cfg = tiny_config(pos_, neg_);
  cfg.cascade_rule = CascadeRule::kTight;
  cfg.cascade_keep = 0.95;
  DetectorModelData model;
  TrainReport report;
  std::string err;
  ASSERT_TRUE(train_detector(cfg, &model, &report, &err)) << err;
  const std::vector<std::uint8_t> trained = build_detector_blob(model, &err);
  std::string out;
  const std::string tool_path = dir_ + "/tool.ubm";
  ASSERT_EQ(run("--model " + model_ + " " + positives_args() + " --keep 0.95 --out " + tool_path, &out, &err), 0)
      << err;
  EXPECT_EQ(trained, bytes_of(tool_path));

  // The same for the toolbox rule with another rejected fraction (train-detector --cascade-reject).
  TrainerConfig looser = tiny_config(pos_, neg_);
  looser.max_positive_rejection = 0.1;
  ASSERT_TRUE(train_detector(looser, &model, &report, &err)) << err;
  const std::vector<std::uint8_t> looser_blob = build_detector_blob(model, &err);
  ASSERT_EQ(
      run("--model " + model_ + " " + positives_args() + " --rule toolbox --reject 0.1 --out " + tool_path, &out, &err),
      0)
      << err;
  EXPECT_EQ(looser_blob, bytes_of(tool_path));
}

TEST_F(TightenCascade, BadInputGetsOneLineNamingTheFile) {
  std::string out, err;
  const std::string out_path = dir_ + "/never.ubm";
  auto refused = [&](const std::string& args, int status, const std::string& needle) {
    EXPECT_EQ(run(args, &out, &err), status) << args;
    EXPECT_NE(err.find(needle), std::string::npos) << args << "\n" << err;
    // One error line (progress bars of the work done before it may precede it).
    std::size_t lines = 0;
    for (std::size_t at = err.find("tighten-cascade:"); at != std::string::npos;
         at = err.find("tighten-cascade:", at + 1))
      ++lines;
    EXPECT_EQ(lines, 1u) << err;
    EXPECT_NE(access(out_path.c_str(), F_OK), 0) << "no output on failure";
  };
  const std::string missing = dir_ + "/missing.ubm";
  refused("--model " + missing + " " + positives_args() + " --out " + out_path, 1, missing);

  const std::string truncated = dir_ + "/truncated.ubm";
  write_bytes(truncated, std::vector<std::uint8_t>(blob_.begin(), blob_.begin() + 100));
  refused("--model " + truncated + " " + positives_args() + " --out " + out_path, 1, truncated);

  const std::string text = dir_ + "/text.ubm";
  std::ofstream(text) << "not a blob\n";
  refused("--model " + text + " " + positives_args() + " --out " + out_path, 1, text);

  std::vector<std::uint8_t> corrupt(blob_);
  corrupt[corrupt.size() - 8] ^= 0x5a;
  const std::string bad_crc = dir_ + "/crc.ubm";
  write_bytes(bad_crc, corrupt);
  refused("--model " + bad_crc + " " + positives_args() + " --out " + out_path, 1, bad_crc);

  BundleSpec spec;
  BundleMemberSpec member;
  member.blob = blob_;
  spec.members = {member};
  const std::string bundle = dir_ + "/bundle.ubm";
  write_bytes(bundle, build_bundle_blob(spec, &err));
  refused("--model " + bundle + " " + positives_args() + " --out " + out_path, 1, bundle);

  refused("--model " + model_ + " --shape fullbody --pos " + pos_ + " --out " + out_path, 1,
          model_ + ": not a fullbody blob");
  refused("--model " + model_ + " " + positives_args() + " --keep 0 --out " + out_path, 2, "--keep");
  refused("--model " + model_ + " " + positives_args() + " --keep x --out " + out_path, 2, "--keep");
  refused("--model " + model_ + " " + positives_args() + " --cv 0.9,2 --out " + out_path, 2, "--cv");
  refused("--model " + model_ + " " + positives_args() + " --rule dbp --out " + out_path, 2, "--rule");
  refused("--model " + model_ + " " + positives_args() + " --reject 1 --out " + out_path, 2, "--reject");
  refused("--model " + model_ + " --shape torso --pos " + pos_ + " --out " + out_path, 2, "--shape");
  refused("--model " + model_ + " " + positives_args() + " --threads 0 --out " + out_path, 2, "--threads");
  const std::string empty = test::image_folder("ubd_tighten_empty", 0, 8, 8, nullptr);
  refused("--model " + model_ + " --shape upperbody --pos " + empty + " --out " + out_path, 1, empty);
  const std::string small = test::image_folder("ubd_tighten_small", 2, 30, 30,
                                               [](int w, int h, int i) { return test::noise_image(w, h, i); });
  refused("--model " + model_ + " --shape upperbody --pos " + small + " --out " + out_path, 1, "img0.png");
  refused("--model " + model_ + " " + positives_args() + " --out " + dir_ + "/no/such/dir/x.ubm", 1,
          dir_ + "/no/such/dir");
  EXPECT_EQ(run("--model " + model_, &out, &err), 2) << "no shape, no positives: usage";
  EXPECT_NE(err.find("usage:"), std::string::npos);
}

}  // namespace
}  // namespace ubd::train
