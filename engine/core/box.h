// Boxes in the toolbox's convention: 0-based continuous pixel coordinates, (x, y) the
// top-left corner, no +1 anywhere (golden/README.md).
#pragma once

namespace ubd {

struct Box {
  float x = 0, y = 0, w = 0, h = 0;
};

struct Detection {
  Box box;          // for a detector bundle: the member's box mapped to the upper-body square
  float score = 0;  // for a bundle: the member's calibrated score
  int member = 0;   // which bundle member found it (0 for a plain detector)
  Box source{};     // the member's own box before mapping (== box for a plain detector)
};

}  // namespace ubd
