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
// Full-body shape: the object box is the 100 x 41 box of window_geometry.h placed so that
// the padded window is the crop's INRIA 64x128 window (person 96 px tall, head top 2 px
// below the box top, centred): object_box() below. Its person-part negatives (when on):
// boxes 0.5x and 0.65x the person's, top-aligned (the upper half taken for a whole person),
// and the full box shifted 0.6 of its width left and right.
//
// Near-miss negatives (upper body, optional): the square 1.45x the upper body (top 0.1 side
// above the head top, IoU 0.46), and the square shifted 0.4 side up and down (IoU 0.43),
// the near-misses (IoU 0.3-0.5) that the nested layouts do not cover.
//
// Lower-part negatives (upper and half body, optional): squares 0.5x, 0.65x and 0.8x the upper
// body, their tops 0.3-0.6 of its side below the head top (IoU 0.19-0.42). Grown to half
// bodies they are a half body found on a person's chest and belly: the commonest strong
// robot-view mistake of the depth-3 half body (12 of its 30 strongest false positives were
// squares 0.47-0.84x the true one and 0.1-0.6 of its side lower), which the nested layouts,
// reaching 0.4 of the side lower at 0.6x, do not cover. Measured worse in the robot view
// (upperbody_dev_experiments.md), so no shipped recipe uses them.
//
// Edge-cut positives: a seeded fraction of the positive windows gets a copy cut as by a
// frame border: 2/3 of them at the bottom, 1/3 on the right or (mirrored copies) the left,
// by 1 up to frame_pad / shrink cells (uniform). The detector scans only windows that
// overhang the frame by at most its padding (12 px = 3 cells), so these are all the cuts
// it can meet: for the upper body, 1-3 of the 3 context cells below the square (the robot
// view, DESIGN.md section 6, cuts every person at or below top + 0.5 h, i.e. at most the
// window's last cell; a frame edge higher up, through the square, hides the person from the
// model at every scale where the square is cut), for the full body the 3 cells below the feet. Larger caps
// (EdgeCutCells) add cuts the detector never meets (the shipped upper-body b recipe was
// measured with bottom 6, side 4). The person-part negatives can get the same cut copies
// (TrainerConfig::edge_cut_part_fraction): a part of a person at the frame's edge, padded as the
// cut positives are, so that the padding alone is no evidence of a person. They also cost people
// cut at the waist, who look the same below the cut (measured, upperbody_dev_experiments.md).
//
// Random negatives: boxes at uniform positions and log-uniform sizes (object size up to
// what the image holds with its context) in the person-free images.
#pragma once

#include <cstdint>
#include <functional>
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
// Person box (height 96, top, centre) in an INRIA-convention crop, width 0.41 h.
Box inria_person(int width, int height);
// The object box of a crop for a shape: the upper-body square, or the full-body box.
Box object_box(WindowShape shape, const WindowGeometry& g, int width, int height);
// The same from an explicit person box (head top to feet; positive_boxes.h): the upper-body
// square (side 0.41 h, top at the head top, centred on the box), the half body grown from it,
// the full-body box of height h / 0.96 with the head top 0.02 of it below its top. For the
// INRIA person box these are the boxes above.
Box upper_body_of_person(const Box& person);
Box object_box_of_person(WindowShape shape, const WindowGeometry& g, const Box& person);
// The DESIGN section-6 upper-body square of a full-body model's detection box.
Box full_body_to_upper_body(const Box& detection);
// Half-body shape: the object box whose upper-body square is `square`, and back.
Box upper_body_to_half_body(const Box& square, const WindowGeometry& g);
Box half_body_to_upper_body(const Box& detection);

// Checks that every crop holds the padded window around its object (refusing "window
// larger than the images") and fills jobs. `image_offset` is the index of paths[0] in the
// caller's image list.
bool positive_jobs(const std::vector<std::string>& paths, int image_offset, const std::vector<double>& rotations,
                   bool mirror, WindowShape shape, const WindowGeometry& g, std::vector<WindowJob>* jobs,
                   std::string* error);
struct PartOptions {
  bool nested = true;  // the six nested/shifted squares (upper body)
  bool near_miss = false;
  bool lower = false;  // the six lower, smaller squares
};
void person_part_jobs(const std::vector<std::string>& paths, int image_offset, WindowShape shape,
                      const WindowGeometry& g, const PartOptions& parts, std::vector<WindowJob>* jobs);
// The person-part object boxes of one person (its box, upper-body square and object box).
std::vector<Box> person_part_boxes(WindowShape shape, const WindowGeometry& g, const PartOptions& parts,
                                   const Box& person, const Box& upper_body, const Box& object);
// The six nested/shifted squares of an upper-body square (exposed for tests).
std::vector<Box> nested_part_squares(const Box& upper_body);
std::vector<Box> near_miss_squares(const Box& upper_body);
std::vector<Box> lower_part_squares(const Box& upper_body);

// Appends to *jobs edge-cut copies of a seeded `fraction` of the jobs it holds on entry (see
// above); `cells` caps the cuts (0 = the frame padding's cells).
struct EdgeCutCells {
  int bottom = 0, side = 0;
};
void add_edge_cut_copies(std::vector<WindowJob>* jobs, double fraction, const EdgeCutCells& cells,
                         const WindowGeometry& g, std::uint64_t seed);

// Frame-cut part mining (TrainerConfig::frame_cut_part_mining): the row at which a copy of
// each image is cut, as by the bottom of a frame, ceil(top + c h) of the person whose object
// box (upper-body square or half body) objects[i] is, c uniform in
// [kFrameCutLow, kFrameCutLow + kFrameCutSpan) (seeded per image): the robot view's cut at the
// waist (DESIGN.md section 6) and a little below it, where a person's own hips, hands and bags
// meet the frame's bottom edge. 0 for an image without an object box.
constexpr double kFrameCutLow = 0.5, kFrameCutSpan = 0.15;
std::vector<int> frame_cut_rows(const std::vector<Box>& objects, WindowShape shape, std::uint64_t seed);

// `count` random boxes spread evenly over the images (image i gets its share; its random
// stream depends only on seed and i). Refuses images smaller than the padded window.
// `accept` (optional) is asked about each box's padded window (image i of paths); a refused
// box is drawn again, at most kMaxDrawsPerWindow times per window.
using WindowFilter = std::function<bool(std::size_t image, const Box& padded)>;
constexpr int kMaxDrawsPerWindow = 20;
bool random_negative_jobs(const std::vector<std::string>& paths, int image_offset, int count, std::uint64_t seed,
                          const WindowGeometry& g, std::vector<WindowJob>* jobs, std::string* error,
                          const WindowFilter& accept = nullptr);

// The padded window (image pixels) around an object box.
Box padded_window(const Box& object, const WindowGeometry& g);

}  // namespace ubd::train
