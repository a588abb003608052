#include "models/eval/robot_view.h"

#include <algorithm>
#include <cmath>

namespace ubd::eval {

const char* view_name(View v) { return v == View::kFull ? "full" : "robot"; }

bool parse_views(const std::string& list, std::vector<View>* out, std::string* error) {
  out->clear();
  if (list.empty()) {
    *error = "no view given (full, robot)";
    return false;
  }
  for (std::size_t s = 0, e; s <= list.size(); s = e + 1) {
    e = list.find(',', s);
    if (e == std::string::npos) e = list.size();
    const std::string name = list.substr(s, e - s);
    if (name.empty()) {
      // "full," or "full,,robot" is a slip, not a request for fewer views.
      *error = "empty item in the view list '" + list + "' (full, robot)";
      return false;
    }
    View v;
    if (name == "full") v = View::kFull;
    else if (name == "robot") v = View::kRobot;
    else {
      *error = "unknown view '" + name + "' (full, robot)";
      return false;
    }
    if (std::find(out->begin(), out->end(), v) != out->end()) {
      *error = "view '" + name + "' given twice";
      return false;
    }
    out->push_back(v);
  }
  return true;
}

int robot_cut_row(const std::vector<Box>& persons) {
  double lowest = 0;
  for (const auto& p : persons) lowest = std::max(lowest, static_cast<double>(p.y) + kRobotCutPerHeight * p.h);
  return static_cast<int>(std::ceil(lowest));
}

int visible_rows(View view, int cut_row, int image_rows) {
  if (view == View::kFull || cut_row <= 0) return image_rows;
  return std::min(cut_row, image_rows);
}

cv::Mat view_image(const cv::Mat& bgr, View view, int cut_row) {
  return bgr.rowRange(0, visible_rows(view, cut_row, bgr.rows));
}

std::vector<Box> clip_to_rows(const std::vector<Box>& regions, int rows) {
  std::vector<Box> out;
  for (Box b : regions) {
    b.h = std::min(b.y + b.h, static_cast<float>(rows)) - b.y;
    if (b.h > 0 && b.w > 0) out.push_back(b);
  }
  return out;
}

}  // namespace ubd::eval
