// Importer of Piotr Dollar's toolbox ACF detectors (acfTrain's `detector` struct in a MAT v5
// file, e.g. AcfInriaDetector.mat) into a ubd detector blob.
//
// What is taken from the file: window sizes (modelDs, modelDsPad), stride, the cascade
// threshold (cascThr, one per tree), channel options (colour space, smoothing, gradient
// normalisation, orientation count), pyramid options (nPerOct, nOctUp, nApprox, lambdas,
// pad, minDs, smooth), NMS options (type, overlap, ovrDnm, thr) and the trees: fids, thrs,
// child and the calibrated leaf values hs (acfTrain already added cascCal to them).
// Feature ids are remapped from the toolbox's column-major c*bh*bw + x*bh + y to
// (channel, row, col). Options the engine cannot reproduce (HOG-style histograms, soft
// binning, custom channels, full-circle orientations, other colour spaces) are refused.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "models/format/detector_blob.h"

namespace ubd {

struct ToolboxImportReport {
  int trees = 0;
  int nodes_per_tree = 0;
  int depth = 0;  // 2 = complete depth-2 trees (fast path), 0 = general
  std::string name;
};

bool import_toolbox_detector(const std::string& mat_path, DetectorModelData* out, ToolboxImportReport* report,
                             std::string* error);

}  // namespace ubd
