// Where the training windows come from.
//
// Positives: INRIA-convention pedestrian crops (the 64x128 INRIA window, person 96 px tall
// with 16 px above the head, centred; 96x160 files add 16 px on every side). The person box
// is therefore: height 96, top (H - 128)/2 + 16, centre column W/2; checked by eye on the
// mean of the 1208 crops of shared/data/inria_pos (head top at row ~32, feet at ~128). Its
// upper-body square (DESIGN.md section 6): side 0.41*96 = 39.4, x 28.3..67.7, y 32..71.4.
// Each crop gives rotations x mirror windows (paper: 3 rotations 3 degrees apart, mirrored: 6x).
//
// Person-part negatives: the same crops' torso (square top at 0.30 h) and legs (0.55 h)
// squares, IoU < 0.2 with the upper body: hard negatives that look like a person but are
// not an upper body. With `nested`, six more per crop, all IoU < 0.5 with the upper body
// (PASCAL counts them as false positives). The commonest high-scoring mistake of the
// INRIA-trained models on Penn-Fudan is a square 0.6-0.7x the true one, its top ~0.12 of
// the side below the head top, nested over head and chest (a side-view person's narrow
// shoulders fill such a square the way a frontal person's fill the true one; it wins NMS and
// suppresses the right box): squares 0.5x (centred), 0.6x and 0.7x (top 0.12 down), 0.6x
// over the chest, and the full square shifted 0.45 of its side left and right.
//
// Random negatives: squares at uniform positions and log-uniform sizes (object 40 px up to
// what the image holds with its context) in the person-free images.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "models/trainer/window_geometry.h"
#include "models/trainer/window_jobs.h"

namespace ubd::train {

constexpr double kInriaPersonHeight = 96.0;
constexpr double kInriaWindowHeight = 128.0;
constexpr double kInriaTopMargin = 16.0;

// Upper-body square of the person in an INRIA-convention crop of this size.
Box inria_upper_body(int width, int height);

// Checks that every crop holds the padded window around its upper body (refusing "window
// larger than the images") and fills jobs. `image_offset` is the index of paths[0] in the
// caller's image list.
bool positive_jobs(const std::vector<std::string>& paths, int image_offset, const std::vector<double>& rotations,
                   bool mirror, const WindowGeometry& g, std::vector<WindowJob>* jobs, std::string* error);
void person_part_jobs(const std::vector<std::string>& paths, int image_offset, bool nested,
                      std::vector<WindowJob>* jobs);
// The six nested/shifted squares of an upper-body square (exposed for tests).
std::vector<Box> nested_part_squares(const Box& upper_body);

// `count` random squares spread evenly over the images (image i gets its share; its random
// stream depends only on seed and i). Refuses images smaller than the padded window.
bool random_negative_jobs(const std::vector<std::string>& paths, int image_offset, int count, std::uint64_t seed,
                          const WindowGeometry& g, std::vector<WindowJob>* jobs, std::string* error);

}  // namespace ubd::train
