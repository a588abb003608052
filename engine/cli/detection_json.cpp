#include "engine/cli/detection_json.h"

#include <cstdio>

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

bool DetectionJsonWriter::open(const std::string& path, std::string* error) {
  first_ = true;
  failed_ = false;
  if (!out_.open(path, error)) return false;
  if (!put("[")) {
    *error = error_;
    return false;
  }
  return true;
}

bool DetectionJsonWriter::put(const std::string& text) {
  if (failed_ || !out_.is_open()) return false;
  // Unbuffered (OutputFile): a record is in the file when its frame is done, and a full disk shows at once.
  if (!out_.write(text.data(), text.size(), &error_)) {
    failed_ = true;
    return false;
  }
  return true;
}

bool DetectionJsonWriter::write_frame(const std::string& name, bool index_name, int width, int height, double ms,
                                      const std::vector<AnnotatedDetection>& detections,
                                      const std::string& extra_fields) {
  if (!out_.is_open()) return true;
  std::string r = first_ ? "\n" : ",\n";
  char b[160];
  std::snprintf(b, sizeof b, ", \"width\": %d, \"height\": %d, \"ms\": %.3f, ", width, height, ms);
  r += "{\"image\": " + (index_name ? name : json_string(name)) + b;
  if (!extra_fields.empty()) r += extra_fields + ", ";
  r += "\"detections\": [";
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const Detection& d = detections[i].detection;
    char t[200];
    std::snprintf(t, sizeof t, "%s{\"x\": %.3f, \"y\": %.3f, \"w\": %.3f, \"h\": %.3f, \"score\": %.4f", i ? ", " : "",
                  d.box.x, d.box.y, d.box.w, d.box.h, d.score);
    r += t;
    if (!detections[i].json_fields.empty()) r += ", " + detections[i].json_fields;
    r += "}";
  }
  r += "]}";
  first_ = false;
  return put(r);
}

bool DetectionJsonWriter::write_error(const std::string& name, bool index_name, const std::string& message) {
  if (!out_.is_open()) return true;
  const std::string r = std::string(first_ ? "\n" : ",\n") + "{\"image\": " + (index_name ? name : json_string(name)) +
                        ", \"error\": " + json_string(message) + "}";
  first_ = false;
  return put(r);
}

bool DetectionJsonWriter::close(std::string* error, const char* interrupted_by) {
  if (!out_.is_open()) return true;
  std::string tail;
  if (interrupted_by != nullptr)
    tail = std::string(first_ ? "\n" : ",\n") + "{\"interrupted\": " + json_string(interrupted_by) + "}";
  tail += "\n]\n";
  if (!put(tail) || !out_.commit(&error_)) {
    out_.abandon();
    *error = error_.empty() ? "error writing the JSON file" : error_;
    return false;
  }
  return true;
}

}  // namespace ubd::cli
