// Synthetic inputs for the trainer's tool tests: images, folders of them, and the smallest
// trainer configuration that runs. Header-only: it needs OpenCV and the offline trainer, which
// only the *_tool_test executables link.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <random>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "models/trainer/trainer.h"
#include "models/trainer/window_geometry.h"
#include "tests/support/temp_path.h"

namespace ubd::test {

// Uniform colour noise, the same for the same seed.
inline cv::Mat noise_image(int w, int h, std::uint64_t seed) {
  cv::Mat img(h, w, CV_8UC3);
  std::mt19937_64 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(rng()), static_cast<uchar>(rng()),
                                          static_cast<uchar>(rng()));
  return img;
}

// Image i of a folder, w x h.
using ImageMaker = std::function<cv::Mat(int w, int h, int i)>;

// A fresh folder temp_path(name), of this test process alone, holding img0.png .. img<count-1>.png made by `make`.
inline std::string image_folder(const std::string& name, int count, int w, int h, const ImageMaker& make) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(temp_path(name));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (int i = 0; i < count; ++i) cv::imwrite((dir / ("img" + std::to_string(i) + ".png")).string(), make(w, h, i));
  return dir.string();
}

// Two boosting rounds of few trees over few windows, one thread: enough to reach every check.
inline train::TrainerConfig small_trainer_config(const std::string& positives, const std::string& negatives) {
  train::TrainerConfig c;
  c.positives_dir = positives;
  c.negatives_dir = negatives;
  c.rounds = {2};
  c.initial_negatives = 10;
  c.min_positives = 6;
  c.threads = 1;
  return c;
}

// The error of a training run that must fail.
inline std::string train_error(const train::TrainerConfig& c) {
  DetectorModelData model;
  train::TrainReport report;
  std::string err;
  EXPECT_FALSE(train::train_detector(c, &model, &report, &err));
  return err;
}

// A training window's sizes: the object box and the padded window in pixels, the window in cells.
struct WindowSizes {
  int object_h, object_w, padded_h, padded_w, cells_h, cells_w;
};

inline void expect_window_sizes(const train::WindowGeometry& g, const WindowSizes& want) {
  EXPECT_EQ(g.object_h, want.object_h) << "object_h";
  EXPECT_EQ(g.object_w, want.object_w) << "object_w";
  EXPECT_EQ(g.padded_h, want.padded_h) << "padded_h";
  EXPECT_EQ(g.padded_w, want.padded_w) << "padded_w";
  EXPECT_EQ(g.cells_h(), want.cells_h) << "cells_h";
  EXPECT_EQ(g.cells_w(), want.cells_w) << "cells_w";
}

}  // namespace ubd::test
