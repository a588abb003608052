// Reader of the TUD Multiview Pedestrians layout (Andriluka, Roth, Schiele, CVPR 2010;
// `cvpr10_multiview_pedestrians/`), so that a user who has that data set can run the
// paper's protocol (train / validate / test):
//   viewpoints_train1.al ... viewpoints_train8.al   one annotation list per viewpoint class
//   viewpoints_validate.al, viewpoints_test.al      all classes; class in <silhouette><id>
//   train/, validate/, test/                        the images, named relative to the root
// An .al file is an XML annotation list:
//   <annotationlist><annotation><image><name>train/x.png</name></image>
//     <annorect><x1>..</x1><y1>..</y1><x2>..</x2><y2>..</y2>
//       <silhouette><id>3</id></silhouette></annorect> ...</annotation> ...</annotationlist>
// Boxes are full-body; the upper body is the 0.41 * height square at the top (DESIGN.md section 6).
// For the training lists the class is the file's number; an annorect's own silhouette id,
// when present, must agree with it (else the reader fails rather than guess).
//
// Viewpoint numbering: TUD's 8 ids go round the circle in 45-degree steps. The default
// mapping below assumes id 1 = right profile (E), then right-back (NE), back (N), left-back
// (NW), left (W), left-front (SW), front (S), right-front (SE). This is our reading of the
// data set's description, not checked against its images here (we do not have them): check a
// few crops (`ubd-offline eval-pose --montage`) and pass another mapping if it differs.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "models/pose/pose_samples.h"

namespace ubd::pose {

using TudClassMap = std::array<int, 8>;  // TUD id - 1 -> our class index
TudClassMap default_tud_class_map();
// Parses "E,NE,N,NW,W,SW,S,SE" (our class names for TUD ids 1..8).
bool parse_tud_class_map(const std::string& text, TudClassMap* out);

enum class TudSplit { kTrain, kValidate, kTest };

// Reads one annotation list. `list_class` is the TUD id (1..8) of a per-class training
// list, or 0 when every annorect carries its own silhouette id.
bool read_tud_annotation_list(const std::string& root, const std::string& list_file, int list_class,
                              const TudClassMap& map, int first_group, std::vector<PoseSample>* out,
                              std::string* error);

// All samples of a split (train reads the 8 per-class lists).
bool read_tud_split(const std::string& root, TudSplit split, const TudClassMap& map, int first_group,
                    std::vector<PoseSample>* out, std::string* error);

}  // namespace ubd::pose
