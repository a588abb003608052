#include "engine/cli/frame_source.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <new>
#include <sys/stat.h>
#include <unistd.h>

#include "engine/cli/command.h"
#include "engine/cli/image_header.h"
#include "engine/cli/input_file.h"
#include "engine/cli/pnm_image.h"

#if UBD_CLI_OPENCV
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#endif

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

#if UBD_CLI_OPENCV
// Frames as 8-bit BGR whatever the decoder produced (grey, BGRA, 16-bit).
cv::Mat to_bgr8(const cv::Mat& in) {
  cv::Mat m = in;
  if (m.depth() != CV_8U) m.convertTo(m, CV_8U, m.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
  if (m.channels() == 1) cv::cvtColor(m, m, cv::COLOR_GRAY2BGR);
  else if (m.channels() == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2BGR);
  return m;
}
#endif

#if UBD_CLI_OPENCV
// What the decoders (libjpeg, libpng, FFmpeg) print to stderr while it is alive, caught so that
// `ubd` can fold it into its own one-line messages instead of letting it through.
class StderrCapture {
 public:
  StderrCapture() {
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_ = file_ != nullptr ? dup(2) : -1;
    if (saved_ >= 0) dup2(fileno(file_), 2);
  }
  ~StderrCapture() { finish(); }
  // Restores stderr; the captured text as one line ("" when nothing was printed).
  std::string finish() {
    if (saved_ < 0) return text_;
    std::fflush(stderr);
    dup2(saved_, 2);
    close(saved_);
    saved_ = -1;
    std::rewind(file_);
    char buf[512];
    const std::size_t n = std::fread(buf, 1, sizeof buf - 1, file_);
    std::fclose(file_);
    file_ = nullptr;
    text_.assign(buf, n);
    for (char& c : text_)
      if (c == '\n' || c == '\r') c = ' ';
    while (!text_.empty() && text_.back() == ' ') text_.pop_back();
    return text_;
  }

 private:
  FILE* file_ = nullptr;
  int saved_ = -1;
  std::string text_;
};
#endif

}  // namespace

bool is_directory(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool is_regular_file(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool is_fifo(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

bool is_image_path(const std::string& path) {
  static const char* const kExtensions[] = {"png", "jpg", "jpeg", "ppm", "pgm", "pnm", "bmp", "tif", "tiff", "webp"};
  const std::string ext = lower_extension(path);
  return std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) { return ext == e; });
}

std::vector<std::string> list_image_directory(const std::string& input) {
  std::vector<std::string> files;
  DIR* dir = opendir(input.c_str());
  if (dir == nullptr) return files;
  while (const dirent* e = readdir(dir)) {
    const std::string path = input + (input.back() == '/' ? "" : "/") + e->d_name;
    if (is_image_path(path) && is_regular_file(path)) files.push_back(path);
  }
  closedir(dir);
  std::sort(files.begin(), files.end());
  return files;
}

bool decode_image_file(const std::string& path, FrameImage* image, std::string* error, std::string* warning) {
  if (warning != nullptr) warning->clear();
  ImageHeader header;
  if (!check_image_file(path, &header, error)) return false;
  try {
#if UBD_CLI_OPENCV
    StderrCapture capture;
    const cv::Mat decoded = cv::imread(path, cv::IMREAD_UNCHANGED);
    const std::string said = capture.finish();
    if (decoded.empty()) {
      *error = "cannot decode image " + path + (said.empty() ? "" : " (" + said + ")");
      return false;
    }
    if (!said.empty() && warning != nullptr) *warning = path + ": the decoder says: " + said;
    const std::string limit = image_size_error(decoded.cols, decoded.rows);
    if (!limit.empty()) {
      *error = path + ": " + limit;
      return false;
    }
    *image = to_bgr8(decoded);
#else
    std::vector<std::uint8_t> bytes;
    if (!read_whole_file(path, &bytes, error, "image")) return false;
    FrameImage m;
    std::string why;
    if (!decode_pnm(bytes.data(), bytes.size(), &m.pixels, &m.cols, &m.rows, &why)) {
      *error = path + ": " + why;
      return false;
    }
    m.data = m.pixels.data();
    m.step[0] = static_cast<std::size_t>(m.cols) * 3;
    *image = std::move(m);
#endif
  } catch (const std::bad_alloc&) {
    *error = path + ": out of memory decoding a " + std::to_string(header.width) + "x" + std::to_string(header.height) +
             " image";
    return false;
  } catch (const std::exception& e) {
    *error = "cannot decode image " + path + ": " + one_line(e.what());
    return false;
  }
  return true;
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
#if UBD_CLI_OPENCV
    if (!capture_.open(std::atoi(index.c_str()))) {
      *error = "cannot open camera " + index;
      return false;
    }
    // The freshest frame, not a queue of old ones, where the driver allows (V4L2 does): a
    // detector slower than the camera then skips frames instead of falling behind.
    capture_.set(cv::CAP_PROP_BUFFERSIZE, 1);
    return true;
#else
    *error = "this build of ubd has no camera support (built without OpenCV)";
    return false;
#endif
  }
  if (is_directory(input)) {
    kind_ = SourceKind::kDirectory;
    files_ = list_image_directory(input);
    if (files_.empty()) {
      *error = "no images in directory " + input;
      return false;
    }
    return true;
  }
  // A named pipe is read once, front to back: only a video stream can come through it (an image
  // is read twice, header check then decoding).
  const bool pipe = is_fifo(input);
  if (!pipe && !is_regular_file(input)) {
    *error = "cannot read '" + input + "': no such file, directory or camera:N";
    return false;
  }
  if (!pipe && is_image_path(input)) {
    kind_ = SourceKind::kImage;
    files_.push_back(input);
    return true;
  }
  kind_ = SourceKind::kVideo;
#if UBD_CLI_OPENCV
  if (!capture_.open(input)) {
    *error = "cannot open '" + input + "' as an image or a video";
    return false;
  }
  return true;
#else
  *error = "cannot open '" + input + "': this build of ubd reads PNM images only (built without OpenCV)";
  return false;
#endif
}

FrameSource::Next FrameSource::next(Frame* frame) {
  error_.clear();
  warning_.clear();
  if (kind_ == SourceKind::kImage || kind_ == SourceKind::kDirectory) {
    if (next_file_ >= files_.size()) return Next::kEnd;
    current_ = files_[next_file_++];
    if (!decode_image_file(current_, &frame->bgr, &error_, &warning_)) return Next::kUnreadable;
    frame->name = current_;
    frame->input = current_;
    frame->from_stream = false;
    return Next::kFrame;
  }
  current_ = input_;
#if UBD_CLI_OPENCV
  cv::Mat m;
  StderrCapture said;
  const bool read = capture_.read(m);
  const std::string text = said.finish();
  if (!text.empty()) warning_ = input_ + " frame " + std::to_string(frame_index_) + ": the decoder says: " + text;
  if (!read || m.empty()) return Next::kEnd;
  const std::string limit = image_size_error(m.cols, m.rows);
  if (!limit.empty()) {
    error_ = input_ + ": " + limit;
    return Next::kUnreadable;
  }
  frame->bgr = to_bgr8(m);
  frame->name = std::to_string(frame_index_++);
  frame->input = input_;
  frame->from_stream = true;
  return Next::kFrame;
#else
  return Next::kEnd;
#endif
}

bool FrameSource::skip() {
  if (kind_ != SourceKind::kVideo && kind_ != SourceKind::kCamera) return false;
#if UBD_CLI_OPENCV
  StderrCapture said;  // decoder chatter about a frame nobody looks at
  const bool grabbed = capture_.grab();
  said.finish();
  if (grabbed) ++frame_index_;
  return grabbed;
#else
  return false;
#endif
}

std::size_t FrameSource::expected_frames() const {
  if (kind_ == SourceKind::kImage || kind_ == SourceKind::kDirectory) return files_.size();
#if UBD_CLI_OPENCV
  if (kind_ == SourceKind::kVideo) {
    const double n = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    return n > 0 && n < 1e12 ? static_cast<std::size_t>(n) : 0;
  }
#endif
  return 0;
}

double FrameSource::fps() const {
#if UBD_CLI_OPENCV
  const double f = kind_ == SourceKind::kVideo || kind_ == SourceKind::kCamera ? capture_.get(cv::CAP_PROP_FPS) : 0;
  return f > 0 && f < 1000 ? f : 0;
#else
  return 0;
#endif
}

}  // namespace ubd::cli
