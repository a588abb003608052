// Aggregated channel features of one frame at one scale (the toolbox's chnsCompute).
//
// USAGE
//   ChannelComputer chn;
//   std::vector<std::uint8_t> buf(ChannelComputer::arena_bytes(cfg, 640, 480));  // once
//   Arena arena(buf.data(), buf.size());
//   chn.init(cfg, 640, 480, arena);
//   ChannelPlanes out; chn.compute(frame, &out);   // no heap allocation
// The output is cropped to a multiple of `shrink`, aggregated (mean over shrink x shrink
// blocks) and NOT post-smoothed (the pyramid does that, as the toolbox does).
//
// STAGES (DESIGN.md section 2), on the image cropped to a multiple of shrink:
//   colour planes --conv_tri(pre_smooth_radius)--> smoothed     (aggregated: the colour channels)
//   smoothed --grad_mag--> M, O;   M --conv_tri(norm_radius)--> S;   M = M / (S + norm_const)
//   M (aggregated: the magnitude channel),  grad_hist(M, O) (the histogram channels),
//   grey plane --lbp--> codes (aggregated: the LBP channel).
// Without colour channels the gradients are taken on the smoothed grey plane.
//
// BUFFERS (ChannelComputer::Buffers, channel_buffers.h), for images up to W x H, stride
// floats per row (W rounded up to 16), window = strip_window_rows() rows:
//   colour[3], gray  W x H   the converted frame (Input::kFrames only; FrameRows fills them top
//                            down, just ahead of the strips that read them)
//   smooth           window  RollingRows: the pre-smoothed gradient input, 1 or 3 planes
//   smooth_stash     pre_smooth_radius rows: finished smoothed rows a filter run would spoil
//   grad             window  RollingRows: plane 0 M, plane 1 O as int32 acos table indices
//                            (float memory read as int32 by grad_hist_acos_index)
//   raw_mag          norm_radius rows: raw M rows the next strip's S reads again
//   norm             window  S of one strip
//   lbp              window  LBP codes of one strip
//   scratch                  conv_tri's row pass
//   out              W/shrink x H/shrink x channels: the aggregated channels, whole image
// ALIASING: lbp is norm's memory when both exist (S is used up before the LBP runs); M is
// normalised in place (rows y0..y1 of grad plane 0), so the last norm_radius raw rows of a
// strip go to raw_mag first and come back once the strip's M is aggregated.
//
// STRIP SCHEDULE (compute_rows; compute_strip in channel_strip.cpp). The image is cut into
// strips of output rows [y0, y1) of equal height (about 64 rows, whole cells), done top to
// bottom. Each stage keeps in its window (RollingRows) the rows the next strip reads again
// and only extends what it has made (smooth_done, grad_done) to what this strip's later
// stages read. A strip inside the image (n = norm_radius, p = pre_smooth_radius; [ ) a span
// of frame rows, clipped to [0, H) at the image's edges; kept = made by the strips above):
//
//   frame row        y0-n      y0        y0+n                    y1         y1+n
//   cells, M/(S+c)             [= the strip =====================)
//   S = conv_tri(M)  [= S rows =============================================)
//   grad  M, O       [. kept ............[= grad_new =======================)
//   smooth                     [. kept ......[= smooth_new =======================)
//   input                            [= smooth_in: smooth_new and p rows each side =====)
//
// Order: input (one request to the ConvertedRows source, with the LBP's rows y0-1 .. y1+1)
//   -> smooth_new (the filter's border rule spoils the p kept rows above it: smooth_stash
//      keeps them across the run) -> colour cells -> grad_new (the band kernel is told which
//      neighbour rows exist: nothing to stash) -> S -> raw_mag keeps rows y1-n .. y1
//   -> M / (S + c) -> magnitude and histogram cells -> raw_mag put back -> LBP cells.
// A window holds strip_rows + 2 * max(n + 1 + p, 1) rows (strip_window_rows(): a strip's
// reach). Every row equals the whole-image computation's bit for bit.
#pragma once

#include <cstddef>

#include "engine/channels/channel_config.h"
#include "engine/channels/channel_planes.h"
#include "engine/channels/frame_bound.h"
#include "engine/core/image_view.h"
#include "engine/core/status.h"
#include "platform/arena.h"

namespace ubd {

// A frame already converted to the channel colour space, as float planes (the pyramid's
// resampled octave images). `colour` holds config.color_channels() planes (L,U,V or grey);
// `gray` is the grey plane of the LBP channel and, when the configuration has no colour
// channels, of the gradients (null when neither needs it). All planes share one stride.
struct ConvertedImage {
  const float* colour[3] = {nullptr, nullptr, nullptr};
  const float* gray = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride = 0;  // floats
};

// Rows of a converted image produced on request, strip by strip (the pyramid resamples its
// exact-level images this way instead of holding them whole).
class ConvertedRows {
 public:
  // Rows [begin, end) of the image: planes as in ConvertedImage, whose first row is row
  // `begin` (width and height give the whole image's size). False when they cannot be made.
  virtual bool rows(int begin, int end, ConvertedImage* out) = 0;

 protected:
  ~ConvertedRows() = default;
};

// Rows of a uint8 frame converted (ChannelComputer::convert) on request into whole-frame
// planes, top-down: the conversion then runs just ahead of the strips that read it, while its
// rows are still in cache. The frame must have passed validate().
class FrameRows final : public ConvertedRows {
 public:
  FrameRows(const ImageView& frame, const ChannelConfig& config, float* const colour[3], float* gray,
            std::ptrdiff_t stride);
  bool rows(int begin, int end, ConvertedImage* out) override;
  // Converts the rows no strip has asked for (the planes then hold the whole frame).
  void convert_rest();

 private:
  ImageView frame_;
  ChannelConfig config_;
  float* colour_[3] = {nullptr, nullptr, nullptr};
  float* gray_ = nullptr;
  std::ptrdiff_t stride_ = 0;
  int converted_ = 0;  // rows [0, converted_) are done
};

class ChannelComputer {
 public:
  // Not copyable: a copy would share the arena blocks (a data race across threads).
  ChannelComputer() = default;
  ChannelComputer(const ChannelComputer&) = delete;
  ChannelComputer& operator=(const ChannelComputer&) = delete;

  // Which inputs init() prepares for: uint8 frames (compute(), needs conversion buffers) or
  // only already converted images (compute_converted(), as the pyramid uses it).
  enum class Input { kFrames, kConvertedOnly };

  // Largest frame the engine can be sized for: keeps every size computation far from
  // overflow, also with a 32-bit size_t (armhf).
  static constexpr int kMaxFrameSide = 1 << 14;
  static constexpr long long kMaxFramePixels = 1LL << 24;
  static bool frame_size_supported(int width, int height) {
    return width > 0 && height > 0 && width <= kMaxFrameSide && height <= kMaxFrameSide &&
           static_cast<long long>(width) * height <= kMaxFramePixels;
  }

  // Bytes of arena (alignment slack included) for frames up to max_width x max_height; 0 for a
  // bad configuration or unsupported size.
  static std::size_t arena_bytes(const ChannelConfig& config, int max_width, int max_height);
  static std::size_t arena_bytes(const ChannelConfig& config, int max_width, int max_height, Input input);
  // Bytes init() takes from an arena that is already aligned (arena_bytes() minus the
  // alignment slack): what an owner that nests a ChannelComputer in its own arena adds.
  static std::size_t layout_bytes(const ChannelConfig& config, int max_width, int max_height, Input input);

  Status init(const ChannelConfig& config, int max_width, int max_height, Arena& arena);
  Status init(const ChannelConfig& config, int max_width, int max_height, Arena& arena, Input input);
  // Errors: kNotInitialised, kNullPointer / kBadImageSize / kBadStride / kBadPixelFormat
  // (validate()), kFrameTooLarge (beyond the init size), kFrameTooSmall (less than one
  // shrink x shrink cell), kInternalError (a bug: a strip buffer too small). `out` then is
  // left untouched.
  Status compute(const ImageView& frame, ChannelPlanes* out);
  Status compute_converted(const ConvertedImage& image, ChannelPlanes* out);
  // The same for an image of width x height whose rows come from `source`, asked for at most
  // strip_window_rows() rows at a time, top to bottom. Also kFrameTooLarge when the source
  // fails.
  Status compute_rows(ConvertedRows& source, int width, int height, ChannelPlanes* out);
  // Most rows compute_rows() asks a source for at once (after init()).
  int strip_window_rows() const;
  // The same before init(), for sizing a source's buffers.
  static int strip_window_rows(const ChannelConfig& config, int max_height);

  // Colour conversion of a frame into float planes of `stride` floats per row: the colour
  // planes of `config` (LUV: 3, grey: 1) and, when gray != null, the grey plane. Grey
  // frames feed LUV as R = G = B. Frames whose pixel count is not a multiple of 4 take the
  // reference's exact-division LUV (scalar; see simd/channels/color/luv_scalar.cpp): that happens in the
  // pyramid, which converts whole frames (chnsPyramid), not in compute(), which crops to
  // multiples of shrink first (chnsCompute). The frame must have passed validate().
  static void convert(const ImageView& frame, const ChannelConfig& config, float* const colour[3], float* gray,
                      std::ptrdiff_t stride);
  // The same for frame rows [begin, end) only (into the same rows of the planes).
  static void convert_rows(const ImageView& frame, const ChannelConfig& config, float* const colour[3], float* gray,
                           std::ptrdiff_t stride, int begin, int end);
  // Whether a configuration needs the separate grey plane (LBP, or gradients without colour).
  static bool needs_gray_plane(const ChannelConfig& config);
  // Checks a configuration (shrink, radii, bins); kOk or kBadConfig.
  static Status check_config(const ChannelConfig& config);

  const ChannelConfig& config() const { return config_; }

 private:
  ChannelConfig config_;
  FrameBound bound_;
  bool ready_ = false;
  Input input_ = Input::kFrames;
  // Working buffers carved from the arena by init(): BUFFERS above, channel_buffers.h.
  struct Buffers;
  Buffers* buffers_ = nullptr;
  // The one layout of the working memory, run on a measuring arena and on the real one.
  static void lay_out(const ChannelConfig& config, int max_width, int max_height, Input input, Arena& arena,
                      Buffers* buffers);
  // The full-resolution stages for output pixel rows [y0, y1) (multiples of shrink).
  Status compute_strip(ConvertedRows& source, ChannelPlanes& planes, int y0, int y1);
  struct Strip;  // channel_strip.cpp: one strip's stages
  Status check_source(const ConvertedImage& image) const;
};

}  // namespace ubd
