// Where `ubd detect` gets frames: an image file, a directory of images (sorted by name), a
// video file, or a camera ("camera:N"). OpenCV decodes; frames come out as 8-bit BGR.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace ubd::cli {

enum class SourceKind { kImage, kDirectory, kVideo, kCamera };

struct Frame {
  cv::Mat bgr;        // 8-bit, 3 channels
  std::string name;   // image path, or the frame index of a video/camera as text
  bool from_stream = false;  // video or camera (frame index names)
};

class FrameSource {
 public:
  // Opens `input`; false and `error` when it cannot be read.
  bool open(const std::string& input, std::string* error);
  enum class Next { kFrame, kEnd, kUnreadable };
  // Next frame. kUnreadable: this entry (an image that does not decode) was skipped, error()
  // says why, and the source can go on.
  Next next(Frame* frame);

  SourceKind kind() const { return kind_; }
  const std::string& input() const { return input_; }
  // Frames expected (0 when unknown, e.g. a camera).
  std::size_t expected_frames() const;
  // Frame rate of a video (0 when unknown); annotated videos are written at this rate.
  double fps() const;
  const std::string& error() const { return error_; }

 private:
  bool read_image(const std::string& path, Frame* frame);

  SourceKind kind_ = SourceKind::kImage;
  std::string input_;
  std::vector<std::string> files_;
  std::size_t next_file_ = 0;
  cv::VideoCapture capture_;
  long frame_index_ = 0;
  std::string error_;
};

// True when `path` has an image extension OpenCV reads (.png .jpg .jpeg .ppm .pgm .bmp .tif .tiff).
bool is_image_path(const std::string& path);

}  // namespace ubd::cli
