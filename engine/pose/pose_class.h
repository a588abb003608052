// The 8 upper-body orientations as seen by the camera (DESIGN.md section 5, data/pose/README):
// S = chest to the camera, N = back to it, E/W = profile facing image-right/left, SE/SW and
// NE/NW the three-quarter views. Index order goes round the compass, so neighbours differ by
// one (mod 8) and a horizontal mirror maps class k to (8 - k) mod 8 (E<->W, NE<->NW, SE<->SW).
#pragma once

#include <cstring>

namespace ubd {

enum class PoseClass : int { N = 0, NE = 1, E = 2, SE = 3, S = 4, SW = 5, W = 6, NW = 7 };
constexpr int kPoseClassCount = 8;

inline const char* pose_class_name(int k) {
  static const char* const kNames[kPoseClassCount] = {"N", "NE", "E", "SE", "S", "SW", "W", "NW"};
  return (k >= 0 && k < kPoseClassCount) ? kNames[k] : "?";
}
inline const char* pose_class_name(PoseClass c) { return pose_class_name(static_cast<int>(c)); }

// Class index of a label such as "SW"; -1 when it is not one of the 8 (e.g. "?" or "x").
inline int parse_pose_class(const char* label) {
  for (int k = 0; k < kPoseClassCount; ++k)
    if (std::strcmp(label, pose_class_name(k)) == 0) return k;
  return -1;
}

inline int mirrored_pose_class(int k) { return (kPoseClassCount - k) % kPoseClassCount; }

// True when the two classes are equal or compass neighbours (acc.2 counts these as correct).
inline bool pose_classes_adjacent(int a, int b) {
  const int d = (a - b + kPoseClassCount) % kPoseClassCount;
  return d == 0 || d == 1 || d == kPoseClassCount - 1;
}

}  // namespace ubd
