// The toolbox importer against the .mat file itself: every split node's (channel, row, col)
// maps back to the toolbox's column-major feature id c*bh*bw + x*bh + y, thresholds, leaf
// values and children are carried over exactly, options come from the file, and files the
// engine cannot reproduce are refused with a message.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/detect/detector_model.h"
#include "models/importer/mat_struct.h"
#include "models/importer/toolbox_importer.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

TEST(ToolboxImporter, RemapsFeatureIdsAndKeepsTreesExactly) {
  const std::string path = test::data_path("golden/AcfInriaDetector.mat");
  DetectorModelData model;
  ToolboxImportReport report;
  std::string error;
  ASSERT_TRUE(import_toolbox_detector(path, &model, &report, &error)) << error;
  EXPECT_EQ(report.trees, 2048);
  EXPECT_EQ(report.depth, 2);

  mat::MatFile file;
  ASSERT_TRUE(file.open(path, "detector", &error)) << error;
  std::vector<double> fids, thrs, child, hs;
  ASSERT_TRUE(mat::numbers(mat::field(file.root(), "clf.fids"), &fids));
  ASSERT_TRUE(mat::numbers(mat::field(file.root(), "clf.thrs"), &thrs));
  ASSERT_TRUE(mat::numbers(mat::field(file.root(), "clf.child"), &child));
  ASSERT_TRUE(mat::numbers(mat::field(file.root(), "clf.hs"), &hs));
  ASSERT_EQ(fids.size(), model.features.size());
  const int bh = 128 / 4, bw = 64 / 4;
  int splits = 0;
  for (std::size_t i = 0; i < fids.size(); ++i) {
    EXPECT_EQ(model.values[i], static_cast<float>(hs[i])) << i;
    if (child[i] == 0) {
      EXPECT_EQ(model.children[i], 0u);
      continue;
    }
    ++splits;
    const auto& f = model.features[i];
    ASSERT_EQ(f.channel * bh * bw + f.col * bh + f.row, static_cast<int>(fids[i])) << "node " << i;
    EXPECT_EQ(model.thresholds[i], static_cast<float>(thrs[i]));
    EXPECT_EQ(model.children[i], static_cast<std::uint32_t>(child[i]) - 1);  // 1-based -> 0-based
  }
  EXPECT_EQ(splits, 2048 * 3);

  const auto& p = model.params;
  EXPECT_EQ(p.model_h, 100);
  EXPECT_EQ(p.padded_w, 64);
  EXPECT_EQ(p.pad_h, 16);
  EXPECT_FLOAT_EQ(p.lambda_histogram, 0.11579f);
  EXPECT_FLOAT_EQ(p.nms_overlap, 0.65f);
  EXPECT_FLOAT_EQ(model.stage_thresholds.front(), -1.f);
  std::vector<std::uint8_t> blob = build_detector_blob(model, &error);
  ASSERT_FALSE(blob.empty()) << error;
  // The shipped blob is exactly this import.
  EXPECT_EQ(blob, test::read_bytes(test::data_path("../models/shipped/acfinria.ubm")))
      << "models/shipped/acfinria.ubm is stale: re-run ubd-offline import-toolbox";
}

TEST(ToolboxImporter, RefusesWhatItCannotRead) {
  DetectorModelData model;
  std::string error;
  EXPECT_FALSE(import_toolbox_detector(test::data_path("golden/README.md"), &model, nullptr, &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
  EXPECT_FALSE(import_toolbox_detector("/nonexistent/model.mat", &model, nullptr, &error));
}

TEST(DetectorBlobBuilder, RefusesAModelTheEngineWouldReject) {
  DetectorModelData model;
  ToolboxImportReport report;
  std::string error;
  ASSERT_TRUE(import_toolbox_detector(test::data_path("golden/AcfInriaDetector.mat"), &model, &report, &error));
  model.features[7 * 3 + 0].channel = 10;  // tree 3's root reads an 11th channel
  EXPECT_TRUE(build_detector_blob(model, &error).empty());
  EXPECT_NE(error.find("tree 3 node 0"), std::string::npos) << error;
}

}  // namespace
}  // namespace ubd
