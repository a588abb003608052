// Where `ubd detect` gets frames: an image file, a directory of images (sorted by name), a
// video file, or a camera ("camera:N"). OpenCV decodes (videos and cameras need it); a build
// without OpenCV reads binary PNM images only. Frames come out as 8-bit BGR.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/cli/frame_image.h"

#if UBD_CLI_OPENCV
#include <opencv2/videoio.hpp>
#endif

namespace ubd::cli {

enum class SourceKind { kImage, kDirectory, kVideo, kCamera };

struct Frame {
  FrameImage bgr;            // 8-bit, 3 channels
  std::string name;          // image path, or the frame index of a video/camera as text
  std::string input;         // the file the frame came from (the image, or the video/camera input)
  bool from_stream = false;  // video or camera (frame index names)
};

class FrameSource {
 public:
  // Opens `input`; false and `error` when it cannot be read.
  bool open(const std::string& input, std::string* error);
  enum class Next { kFrame, kEnd, kUnreadable };
  // Next frame. kUnreadable: this entry (an image that does not decode, or a video frame that
  // cannot be read) was skipped, error() says why; an image source can go on, a stream ends.
  Next next(Frame* frame);
  // Streams: passes over the next frame without decoding it (its index is used up, so later
  // frames keep their names); false at the end. Images: false.
  bool skip();
  // Index the next stream frame will have (frames read or skipped so far).
  long stream_index() const { return frame_index_; }

  SourceKind kind() const { return kind_; }
  const std::string& input() const { return input_; }
  // Frames expected (0 when unknown, e.g. a camera).
  std::size_t expected_frames() const;
  // Frame rate of a video (0 when unknown); annotated videos are written at this rate.
  double fps() const;
  const std::string& error() const { return error_; }
  // What a decoder printed while producing the last frame (e.g. "Premature end of JPEG file"),
  // as one line; "" when it was silent.
  const std::string& warning() const { return warning_; }
  // The path of the entry next() returned last (an image file or the video).
  const std::string& current_path() const { return current_; }

 private:
  SourceKind kind_ = SourceKind::kImage;
  std::string input_;
  std::vector<std::string> files_;
  std::size_t next_file_ = 0;
#if UBD_CLI_OPENCV
  cv::VideoCapture capture_;
#endif
  long frame_index_ = 0;
  std::string error_;
  std::string warning_;
  std::string current_;
};

// True when `path` has an image extension OpenCV reads (.png .jpg .jpeg .ppm .pgm .bmp .tif .tiff).
bool is_image_path(const std::string& path);
bool is_directory(const std::string& path);
bool is_regular_file(const std::string& path);
bool is_fifo(const std::string& path);  // a named pipe (mkfifo)
// The image files of a directory, sorted by name (what a directory input processes).
std::vector<std::string> list_image_directory(const std::string& dir);

}  // namespace ubd::cli
