// Positives from crops with an explicit person box (side and three-quarter views from VIPeR
// and PETA, whose geometry is not INRIA's): CSV lines `file,x,y,w,h`, the person's box from
// head top to feet in 0-based continuous pixels, as detector output. The trained shape's
// object box is derived from the person box by the same rules as for the INRIA crops
// (object_box_of_person, training_windows.h). Where the padded window and the feature margin
// run past the crop, cut_window replicates the border pixels and compute_window_features
// zeroes the non-colour channels of the cells outside it: the pyramid's padding at a frame
// border (window_jobs.h), the only border treatment the runtime has.
//
// CSV: one box a line (positive_box_csv.h). A relative file name is taken from `root` (the
// shipped CSVs name files below shared/data). Refused, naming the CSV and line: what the line
// reader refuses, an unreadable CSV or image, and a box whose edge lies outside the image by more
// than kBoxOverhang of its height (a box that far out belongs to another crop or another convention).
//
// Person-part negatives of these crops are kept only where the part's object box lies within
// the crop to kPartOverhang of its size on every side: the torso, legs and nested squares
// are inside the person and qualify; the sideways-shifted and enlarged squares of a tight
// 48 px wide crop would be mostly replicated border, a picture of nothing the runtime sees.
// Parts that do qualify carry the same border padding as the crop's positives, so the
// padding itself does not tell a positive from a negative.
#pragma once

#include <string>
#include <vector>

#include "engine/core/box.h"
#include "models/trainer/positive_box_csv.h"
#include "models/trainer/training_windows.h"
#include "models/trainer/window_jobs.h"

namespace ubd::train {

constexpr double kBoxOverhang = 0.05;   // of the person box's height, per side
constexpr double kPartOverhang = 0.10;  // of the part's object box size, per side

// Reads the CSVs in order, stopping after max_boxes lines in all (0 = all), and checks every
// image and box (see above). Errors begin with `flag`, the option that named the CSVs
// ("--pos-boxes" or "--part-boxes"), so the user knows which list holds the bad file.
bool read_positive_boxes(const std::vector<std::string>& csvs, const std::string& root, int max_boxes,
                         const std::string& flag, std::vector<PositiveBox>* out, std::string* error);

// One entry of the image list per box: jobs for box i use image image_offset + i.
void positive_box_jobs(const std::vector<PositiveBox>& boxes, int image_offset, const std::vector<double>& rotations,
                       bool mirror, WindowShape shape, const WindowGeometry& g, std::vector<WindowJob>* jobs);
void positive_box_part_jobs(const std::vector<PositiveBox>& boxes, int image_offset, WindowShape shape,
                            const WindowGeometry& g, const PartOptions& parts, std::vector<WindowJob>* jobs);

}  // namespace ubd::train
