// Error codes of the engine. Every public call returns one; none throws.
#pragma once

namespace ubd {

enum class Status {
  kOk = 0,
  kNullPointer,     // a required pointer (image data, arena, output) is null
  kBadImageSize,    // width or height <= 0
  kBadStride,       // row stride smaller than a row of pixels
  kBadPixelFormat,  // pixel format not accepted by this call
  kFrameTooLarge,   // frame larger than the maximum the engine was sized for
  kFrameTooSmall,   // frame smaller than the model window: nothing can be found
  kArenaTooSmall,   // the buffer handed to init() is smaller than arena_bytes()
  kNotInitialised,  // run before a successful init()
  kBadConfig,       // inconsistent configuration
  kBadModel,        // model blob rejected (see the blob reader's message)
  kBadBox,          // a box outside the frame or too small to classify
  kOutputTooSmall,  // caller's output array cannot hold the results
  kInternalError,   // a buffer sized at init() did not hold a frame within the init size: a bug in ubd
};

const char* status_message(Status s);

}  // namespace ubd
