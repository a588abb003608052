// Offline: decode the images of a sample list once and keep each sample's 64x64 grey crop
// (made by the engine's crop code, so training sees exactly what the runtime sees), then
// turn crops into feature matrices with the engine's PoseFeatureExtractor.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/pose/pose_feature_set.h"
#include "models/pose/pose_samples.h"

namespace ubd::pose {

constexpr int kCropBytes = kPoseCropSize * kPoseCropSize;

struct CropSet {
  std::vector<std::uint8_t> pixels;  // n * kCropBytes, sample i at i * kCropBytes
  std::vector<std::uint8_t> colour;  // n * 3 * kCropBytes: the same crops in BGR (the +luv sets)
  std::size_t size() const { return pixels.size() / kCropBytes; }
  const std::uint8_t* crop(std::size_t i) const { return pixels.data() + i * kCropBytes; }
  const std::uint8_t* colour_crop(std::size_t i) const { return colour.data() + i * 3 * kCropBytes; }
};

// Crops every sample, grey and BGR (mirrored ones flipped); images are decoded once each (OpenCV, BGR).
// Uses up to `threads` threads and shows progress. False with *error on an unreadable image
// or a box the engine rejects.
bool make_crops(const std::vector<PoseSample>& samples, int threads, CropSet* out, std::string* error);

// Feature columns (dims x n, each L2-normalised) of the crops, by the engine's extractor.
bool crop_features(const CropSet& crops, const PoseFeatureSpec& spec, int threads, Eigen::MatrixXf* out,
                   std::string* error);

// Writes a grid of crops (up to `max_count`, 8 per row, 2x enlarged) to a PNG so the
// upper-body geometry of each source can be checked by eye.
bool write_crop_montage(const CropSet& crops, const std::vector<std::size_t>& indices, const std::string& png,
                        std::string* error);

// Writes the pixel-wise mean of the crops `indices` (64x64, contrast stretched, 4x enlarged,
// with a grid every 8 px, the centre lines red) to a PNG: a systematic offset of the person
// between two sources shows up as shifted head and shoulder outlines in their means.
bool write_mean_crop(const CropSet& crops, const std::vector<std::size_t>& indices, const std::string& png,
                     std::string* error);

}  // namespace ubd::pose
