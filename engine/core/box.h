// Boxes in the toolbox's convention: 0-based continuous pixel coordinates, (x, y) the
// top-left corner, no +1 anywhere (golden/README.md).
#pragma once

namespace ubd {

struct Box {
  float x = 0, y = 0, w = 0, h = 0;
};

struct Detection {
  Box box;
  float score = 0;
};

}  // namespace ubd
