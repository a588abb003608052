// The line reader of the positive-box CSVs (`train-detector --pos-boxes`, positive_boxes.h), kept
// apart from the image checks so that it needs no OpenCV and no files: the libFuzzer target
// tests/fuzz/pos_boxes_csv_fuzzer.cpp drives it from memory.
//
// Format: one box a line, `file,x,y,w,h`; blank lines, lines starting with '#' and a first line
// `file,x,y,w,h` are skipped, as are spaces, tabs and '\r' around fields. Refused, naming the CSV
// and line: a line without five fields, an empty file name, a number that does not parse, is not
// finite or exceeds 1e7 in magnitude, and w or h below 1.
#pragma once

#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "engine/core/box.h"

namespace ubd::train {

struct PositiveBox {
  std::string path;           // image file (root applied)
  Box person;                 // head top to feet
  int width = 0, height = 0;  // of the image (set by the image check)
};

// Checks one parsed box further (positive_boxes.cpp opens its image); false with *why to refuse it.
using PositiveBoxCheck = std::function<bool(PositiveBox* box, std::string* why)>;

// Appends the boxes of one CSV stream to *out, each passed through `check` (may be empty), until
// out holds max_boxes (0 = no limit). A relative file name is joined to `root` (empty: as written).
// False with *error = "<csv_name>:<line>: <why>" at the first refused line.
bool read_positive_box_csv(std::istream& in, const std::string& csv_name, const std::string& root, int max_boxes,
                           const PositiveBoxCheck& check, std::vector<PositiveBox>* out, std::string* error);

}  // namespace ubd::train
