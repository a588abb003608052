// Labelled upper-body samples for pose training and evaluation: where each image is, which
// square of it is the upper body, its class, and which samples must stay together in a split.
//
// Upper-body squares (DESIGN.md section 6: side 0.41 * person height, top at the head,
// centred on the person), per source, checked on the images (`ubd-offline eval-pose --montage`):
//   INRIA 96x160  person ~96 px tall from row 32, centred at x = 48  -> x 28.3..67.7, y 32..71.4
//   MIT   64x128  person ~98 px tall from row 15, centred at x = 32  -> x 11.9..52.1, y 15..55.2
//   VIPeR 48x128  person from row ~3.5 to the bottom (~124 px), x = 24 -> side 50.8, 1.4 px wider than
//                 the crop on each side (the crop code replicates the border there)
//   Penn-Fudan    from the 1-based inclusive annotation box (data/README): h = y1 - y0 + 1,
//                 cx = (x0 + x1) / 2 - 0.5, top = y0 - 1
//   TUD Multiview from the full-body annorect (x1, y1, x2, y2): h = y2 - y1, top = y1
//   PETA crops of varying size W x H, person centred at x = W/2; head top and person height as
//                 fractions of H, per set, measured on the mean images of the labelled crops
//                 (row where the centre columns' contrast against the crop border rises; feet row
//                 likewise from the bottom):
//                 TownCentre top 0.055 H, height 0.92 H;  CUHK (80x160) top 0.055 H, height 0.91 H;
//                 GRID top 0.015 H, height 0.955 H;  3DPeS top 0.015 H, height 0.965 H
#pragma once

#include <string>
#include <vector>

#include "engine/core/box.h"

namespace ubd::pose {

enum class PoseSource { kInria, kViper, kMit, kPennFudan, kTud, kTownCentre, kGrid, kCuhk, k3dpes };
const char* pose_source_name(PoseSource s);

struct PoseSample {
  std::string image;  // path of the image file
  Box box;            // upper-body square in that image (toolbox convention)
  int label = -1;     // class index 0..7 (engine/pose/pose_class.h); already swapped when mirrored
  PoseSource source = PoseSource::kInria;
  int group = -1;                // samples with the same group go to the same side of any split
  bool mirrored = false;         // use the horizontally flipped crop
  int via_px = 0;                // > 0: crop at most at this side first, then resample to 64 (resolution match)
  bool jittered = false;         // a training copy with the box moved (never a test sample)
  int image_w = 0, image_h = 0;  // image size when the reader knows it (PETA), else 0
  bool detector_like = false;    // a test copy with the box moved like a detector's (never trains)
};

// Upper-body square of a person of height h whose head top is at `top`, centred on cx.
Box upper_body_square(float cx, float top, float person_height);

// Readers of data/pose/*.csv (`data_root` is the data/ directory). Rows labelled '?' or 'x'
// are skipped. Each returns false and sets *error when a file cannot be read or parsed.
// Groups: VIPeR person id (both camera views share it); every other sample its own group.
// `first_group` keeps group numbers of different readers apart.
bool read_inria_pose(const std::string& data_root, int first_group, std::vector<PoseSample>* out, std::string* error);
bool read_viper_pose(const std::string& data_root, int first_group, std::vector<PoseSample>* out, std::string* error);
bool read_mit_pose(const std::string& data_root, int first_group, std::vector<PoseSample>* out, std::string* error);
// peta_pose.csv (file,label; file relative to peta/, first directory = the set). Every image is
// opened to size its box: a missing or undecodable crop, an unknown set or class, or a crop
// whose upper-body square is below kMinPoseBoxSide fails with the file and row named. Groups:
// TownCentre <person>_<frame>, GRID <id>_<camera>_..., 3DPeS <id>_<sequence>_... share a group per
// person; CUHK <n> one group per crop.
bool read_peta_pose(const std::string& data_root, int first_group, std::vector<PoseSample>* out, std::string* error);
bool read_pennfudan_dev_pose(const std::string& data_root, int first_group, std::vector<PoseSample>* out,
                             std::string* error);

// Appends the mirror image of every sample (label mirrored, same group).
void add_mirrors(std::vector<PoseSample>* samples);

// Largest group number used (so the next reader can start after it); -1 when empty.
int max_group(const std::vector<PoseSample>& samples);

}  // namespace ubd::pose
