#include "engine/cli/detection_drawing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#if UBD_CLI_OPENCV
#include <opencv2/imgproc.hpp>
#endif

namespace ubd::cli {

#if UBD_CLI_OPENCV

void draw_detections(FrameImage& canvas, const std::vector<AnnotatedDetection>& detections,
                     const std::vector<const DetectionAnnotator*>& annotators) {
  // Line width grows with the frame so boxes stay visible on large images.
  const int thickness = std::max(1, static_cast<int>(std::lround(std::max(canvas.cols, canvas.rows) / 400.0)));
  const cv::Scalar box_colour(0, 220, 0), text_colour(255, 255, 255), text_back(0, 120, 0);
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const AnnotatedDetection& a = detections[i];
    const Box& b = a.detection.box;
    const cv::Point p0(static_cast<int>(std::lround(b.x)), static_cast<int>(std::lround(b.y)));
    const cv::Point p1(static_cast<int>(std::lround(b.x + b.w)), static_cast<int>(std::lround(b.y + b.h)));
    cv::rectangle(canvas, p0, p1, box_colour, thickness);
    char text[64];
    std::snprintf(text, sizeof text, "%.1f%s%s", a.detection.score, a.label.empty() ? "" : " ", a.label.c_str());
    int baseline = 0;
    const double scale = 0.4 * thickness;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
    const cv::Point origin(p0.x, std::max(size.height + 2, p0.y - 3));
    cv::rectangle(canvas, origin + cv::Point(0, baseline), origin + cv::Point(size.width, -size.height - 2), text_back,
                  cv::FILLED);
    cv::putText(canvas, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, text_colour, 1, cv::LINE_AA);
    for (const DetectionAnnotator* annotator : annotators) annotator->draw(canvas, i, a);
  }
}

#endif

}  // namespace ubd::cli
