// The two views of an annotated image that `ubd-offline eval-detect` scores (DESIGN.md section 6):
// the full image, and the robot view, the same image cut just below the lowest annotated
// waist, which is what a robot's camera sees of people at close range (legs out of frame).
//
// USAGE
//   std::vector<View> views; std::string err;
//   parse_views("full,robot", &views, &err);
//   const int cut = robot_cut_row(img.persons);        // rows [0, cut) stay in view
//   cv::Mat seen = view_image(bgr, View::kRobot, cut);  // what the detectors run on
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/core/box.h"

namespace ubd::eval {

enum class View { kFull, kRobot };

// Where the robot view cuts a person: at the waist, half the pedestrian height below its top.
// Every upper-body square (side 0.41 h from the top) therefore stays inside the cut image.
constexpr double kRobotCutPerHeight = 0.5;

const char* view_name(View v);  // "full", "robot"

// Comma list of view names; order kept, duplicates refused.
bool parse_views(const std::string& list, std::vector<View>* out, std::string* error);

// ceil(max over persons of (top + 0.5 h)) for 0-based continuous boxes (top = y0 - 1 and
// h = y1 - y0 + 1 of the 1-based inclusive annotation); 0 when there is nobody to keep in view.
int robot_cut_row(const std::vector<Box>& persons);

// Rows the detectors see in `view` of an image with `image_rows` rows: all of them in the
// full view; in the robot view min(cut, image_rows), or all when the cut is 0 (no person:
// nothing defines a waist, so the image is left whole).
int visible_rows(View view, int cut_row, int image_rows);

// The image the detectors run on: a view of `bgr`'s top rows (no copy; still continuous).
cv::Mat view_image(const cv::Mat& bgr, View view, int cut_row);

// Regions cut at the bottom row of the view (empty ones dropped). Only the bottom edge moves,
// so the two views differ by nothing but the cut.
std::vector<Box> clip_to_rows(const std::vector<Box>& regions, int rows);

}  // namespace ubd::eval
