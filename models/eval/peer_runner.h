// Runs an OpenCV peer over an annotated set in one view, or reads its earlier run from a cache
// folder. Peers are slow (DPM ~0.1 s per image), so runs are kept as detection CSVs plus the
// mean time; the cache key holds the peer, the set's folder name and the view, so that a
// robot-view run is never taken for a full-view one (or one set's for another's).
#pragma once

#include <string>
#include <vector>

#include "models/eval/annotation.h"
#include "models/eval/detection_csv.h"
#include "models/eval/peer_detectors.h"
#include "models/eval/robot_view.h"

namespace ubd::eval {

// "<cache>/<peer>_<set>_<view>" (without extension); "" when cache is "".
std::string peer_cache_stem(const std::string& cache, const std::string& peer_name, const std::string& set_root,
                            View view);

// Detections by image base name, in the view's (cut) image coordinates, which equal the full
// image's: the cut keeps the top rows.
bool run_peer_over_set(PeerDetector& peer, const std::vector<AnnotatedImage>& set, const std::string& set_root,
                       View view, const std::string& cache, DetectionsByImage* dets, double* ms_per_image,
                       std::string* error);

}  // namespace ubd::eval
