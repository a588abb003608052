#include "engine/cli/detection_json.h"

namespace ubd::cli {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

DetectionJsonWriter::~DetectionJsonWriter() {
  std::string ignored;
  close(&ignored);
}

bool DetectionJsonWriter::open(const std::string& path, std::string* error) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    *error = "cannot open " + path + " for writing";
    return false;
  }
  std::fputs("[", file_);
  first_ = true;
  return true;
}

void DetectionJsonWriter::write_frame(const std::string& name, bool index_name, int width, int height, double ms,
                                      const std::vector<AnnotatedDetection>& detections) {
  if (file_ == nullptr) return;
  std::fprintf(file_, "%s\n{\"image\": %s, \"width\": %d, \"height\": %d, \"ms\": %.3f, \"detections\": [",
               first_ ? "" : ",", index_name ? name.c_str() : json_string(name).c_str(), width, height, ms);
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const Detection& d = detections[i].detection;
    std::fprintf(file_, "%s{\"x\": %.3f, \"y\": %.3f, \"w\": %.3f, \"h\": %.3f, \"score\": %.4f", i ? ", " : "",
                 d.box.x, d.box.y, d.box.w, d.box.h, d.score);
    if (!detections[i].json_fields.empty()) std::fprintf(file_, ", %s", detections[i].json_fields.c_str());
    std::fputs("}", file_);
  }
  std::fputs("]}", file_);
  std::fflush(file_);
  first_ = false;
}

bool DetectionJsonWriter::close(std::string* error) {
  if (file_ == nullptr) return true;
  std::fputs("\n]\n", file_);
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) *error = "error writing the JSON file";
  return ok;
}

}  // namespace ubd::cli
