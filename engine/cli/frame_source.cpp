#include "engine/cli/frame_source.h"

#include <algorithm>
#include <cstdlib>
#include <cctype>
#include <dirent.h>
#include <sys/stat.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace ubd::cli {
namespace {

std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool is_directory(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool is_regular_file(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// Frames as 8-bit BGR whatever the decoder produced (grey, BGRA, 16-bit).
cv::Mat to_bgr8(const cv::Mat& in) {
  cv::Mat m = in;
  if (m.depth() != CV_8U) m.convertTo(m, CV_8U, m.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
  if (m.channels() == 1) cv::cvtColor(m, m, cv::COLOR_GRAY2BGR);
  else if (m.channels() == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2BGR);
  return m;
}

}  // namespace

bool is_image_path(const std::string& path) {
  static const char* const kExtensions[] = {"png", "jpg", "jpeg", "ppm", "pgm", "pnm", "bmp", "tif", "tiff", "webp"};
  const std::string ext = lower_extension(path);
  return std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) { return ext == e; });
}

bool FrameSource::open(const std::string& input, std::string* error) {
  input_ = input;
  if (input.rfind("camera:", 0) == 0) {
    const std::string index = input.substr(7);
    if (index.empty() || !std::all_of(index.begin(), index.end(), ::isdigit)) {
      *error = "'" + input + "': expected camera:N with N a device number";
      return false;
    }
    // Device numbers are small; a long digit string is a typo, not a device (and would
    // overflow an int).
    if (index.size() > 4) {
      *error = "'" + input + "': camera number out of range";
      return false;
    }
    kind_ = SourceKind::kCamera;
    if (!capture_.open(std::atoi(index.c_str()))) {
      *error = "cannot open camera " + index;
      return false;
    }
    return true;
  }
  if (is_directory(input)) {
    kind_ = SourceKind::kDirectory;
    DIR* dir = opendir(input.c_str());
    if (dir == nullptr) {
      *error = "cannot list directory " + input;
      return false;
    }
    while (const dirent* e = readdir(dir)) {
      const std::string path = input + (input.back() == '/' ? "" : "/") + e->d_name;
      if (is_image_path(path) && is_regular_file(path)) files_.push_back(path);
    }
    closedir(dir);
    std::sort(files_.begin(), files_.end());
    if (files_.empty()) {
      *error = "no images in directory " + input;
      return false;
    }
    return true;
  }
  if (!is_regular_file(input)) {
    *error = "cannot read '" + input + "': no such file, directory or camera:N";
    return false;
  }
  if (is_image_path(input)) {
    kind_ = SourceKind::kImage;
    files_.push_back(input);
    return true;
  }
  kind_ = SourceKind::kVideo;
  if (!capture_.open(input)) {
    *error = "cannot open '" + input + "' as an image or a video";
    return false;
  }
  return true;
}

bool FrameSource::read_image(const std::string& path, Frame* frame) {
  const cv::Mat decoded = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (decoded.empty()) {
    error_ = "cannot decode image " + path;
    return false;
  }
  frame->bgr = to_bgr8(decoded);
  frame->name = path;
  frame->from_stream = false;
  return true;
}

FrameSource::Next FrameSource::next(Frame* frame) {
  error_.clear();
  if (kind_ == SourceKind::kImage || kind_ == SourceKind::kDirectory) {
    if (next_file_ >= files_.size()) return Next::kEnd;
    return read_image(files_[next_file_++], frame) ? Next::kFrame : Next::kUnreadable;
  }
  cv::Mat m;
  if (!capture_.read(m) || m.empty()) return Next::kEnd;
  frame->bgr = to_bgr8(m);
  frame->name = std::to_string(frame_index_++);
  frame->from_stream = true;
  return Next::kFrame;
}

std::size_t FrameSource::expected_frames() const {
  if (kind_ == SourceKind::kImage || kind_ == SourceKind::kDirectory) return files_.size();
  if (kind_ == SourceKind::kVideo) {
    const double n = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  return 0;
}

double FrameSource::fps() const {
  const double f = kind_ == SourceKind::kVideo || kind_ == SourceKind::kCamera ? capture_.get(cv::CAP_PROP_FPS) : 0;
  return f > 0 && f < 1000 ? f : 0;
}

}  // namespace ubd::cli
