// The CSV of `ubd classify --boxes`: header `image,x,y,w,h`, one upper-body box per row in the
// toolbox convention (0-based continuous pixels), finite numbers only; image paths relative to the
// CSV's directory unless absolute. A malformed row rejects the file with its line number.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "engine/core/box.h"

namespace ubd::cli {

struct BoxRow {
  std::string image;
  Box box;
};

bool read_boxes(const std::string& path, std::vector<BoxRow>* rows, std::string* error);
// The same from a stream; `path` names the file in messages and anchors relative image paths.
bool parse_boxes(std::istream& in, const std::string& path, std::vector<BoxRow>* rows, std::string* error);

}  // namespace ubd::cli
