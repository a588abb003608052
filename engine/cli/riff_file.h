// Whether a RIFF file (an AVI video) holds every byte its header says it has. OpenCV's VideoWriter
// reports no write error: when the disk fills or the file-size limit is reached, it still patches
// the chunk sizes it meant to write into the header, so a file shorter than its chunks is one
// that lost data.
#pragma once

#include <string>

namespace ubd::cli {

// true when the top-level chunks ("RIFF" "AVI ", then "RIFF" "AVIX" in OpenDML files over 1 GB)
// end exactly at the end of the file; false with `why` otherwise.
bool riff_file_is_whole(const std::string& path, std::string* why);

}  // namespace ubd::cli
