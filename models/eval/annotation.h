// Reader of PASCAL "Annotation Version 1.00" text files (Penn-Fudan, INRIA Person). The
// persons' upper-body squares (the ground truth) come from engine/core/upper_body.h.
//
// USAGE
//   std::vector<AnnotatedImage> set; std::string err;
//   if (!read_pascal_dataset("/work/shared/data/pennfudan", &set, &err)) puts(err.c_str());
//   Box ub = person_upper_body(set[0].persons[0]);   // engine/core/upper_body.h
// Coordinates: the file's pixels are 1-based and inclusive, so (x0,y0)-(x1,y1) covers the
// continuous 0-based region [x0-1, x1] x [y0-1, y1]; boxes here are in that continuous form
// (engine/core/box.h), i.e. x = x0-1, w = x1-x0+1.
#pragma once

#include <string>
#include <vector>

#include "engine/core/box.h"

namespace ubd::eval {

struct AnnotatedImage {
  std::string annotation_path;
  std::string image_path;  // resolved on disk (empty if the annotation names none)
  int width = 0, height = 0;
  std::vector<Box> persons;  // pedestrian boxes, 0-based continuous
};

// Parses one annotation file. `image_root` is where image paths are resolved: the file's
// "Image filename" is tried relative to image_root, its parent, then by its base name in
// image_root/PNGImages, image_root/pos and image_root itself.
bool read_pascal_annotation(const std::string& path, const std::string& image_root, AnnotatedImage* out,
                            std::string* error);

// A dataset folder with Annotation/*.txt (in the order of list.txt when present, which names
// the images, else sorted by file name). Every listed image must resolve and be readable by name.
bool read_pascal_dataset(const std::string& root, std::vector<AnnotatedImage>* out, std::string* error);

}  // namespace ubd::eval
