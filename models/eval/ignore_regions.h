// Ignore regions for unannotated people (data/pennfudan/ignore_upper_bodies.csv), applied as
// the toolbox's bbGt applies ignored ground truth: after PASCAL matching against the annotated
// people, a detection that matched nobody and lies at least half inside an ignore region (by
// its own area) is dropped, neither a hit nor a false positive. A detection that matched an
// annotated person stays a hit wherever it lies.
//
// USAGE
//   IgnoreRegionsByImage ignore; std::string err;
//   read_ignore_regions(".../ignore_upper_bodies.csv", &ignore, &err);
//   auto m = match_detections(dets, truth);
//   mark_ignored(dets, ignore["FudanPed00009.png"], &m);
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/core/box.h"
#include "models/eval/matching.h"

namespace ubd::eval {

// "At least half inside" (bbGt's overlap against an ignore box is intersection / detection area).
constexpr double kIgnoreCoverage = 0.5;

using IgnoreRegionsByImage = std::map<std::string, std::vector<Box>>;  // key: image base name

// CSV "image,x,y,w,h,kind" with a header line; boxes 0-based continuous; kind is not used.
bool read_ignore_regions(const std::string& path, IgnoreRegionsByImage* out, std::string* error);

// Intersection of `d` with `region` divided by the area of `d` (0 for an empty `d`).
double coverage_by(const Box& d, const Box& region);

// Sets `ignored` on the false positives of `matches` (from match_detections over `detections`)
// that some region covers by at least kIgnoreCoverage.
void mark_ignored(const std::vector<Detection>& detections, const std::vector<Box>& regions,
                  std::vector<MatchedDetection>* matches);

}  // namespace ubd::eval
