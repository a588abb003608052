// The reader under every per-image box list on disk (detections, ignore regions): CSV lines
// "image,x,y,w,h[,more]" keyed by the image's base name, boxes 0-based continuous, CRLF
// tolerated, blank lines skipped, a first line that does not parse taken as the header.
#pragma once

#include <functional>
#include <string>

namespace ubd::eval {

// Called for each data line with the image name and the first `numbers` numbers after it;
// false (with *error) stops the read. `line` is 1-based, for messages.
using ImageCsvRow = std::function<bool(const std::string& image, const float* values, int line, std::string* error)>;

// `what` names the file in the open error ("detections file"); `layout` is the expected line
// in the parse error ("image,x,y,w,h,score"). At most 8 numbers.
bool read_image_box_csv(const std::string& path, const char* what, const char* layout, int numbers,
                        const ImageCsvRow& row, std::string* error);

}  // namespace ubd::eval
