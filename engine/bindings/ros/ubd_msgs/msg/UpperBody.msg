# One upper body found by ubd in an image (pixel coordinates of that image, 0-based, continuous,
# (x, y) = top-left corner).
float32 x
float32 y
float32 width
float32 height
# Cascade score (higher = more confident; AcfInria: about 0 at the cascade threshold, 30-100 for clear people).
float32 score
# The detector's window (a pedestrian-shaped box for full-body models; the upper body above is
# its top width x width square).
float32 box_x
float32 box_y
float32 box_width
float32 box_height
# Orientation as seen by the camera: 0..7 = N, NE, E, SE, S, SW, W, NW (N = back to the camera,
# S = facing it, E/W = profile facing image-right/left); ORIENTATION_UNKNOWN without a pose model
# or when the upper body leaves the image.
int8 ORIENTATION_UNKNOWN=-1
int8 orientation
string orientation_name
float32[8] orientation_scores
