# Every upper body ubd found in one image, best score first.
# header: the image's header (its stamp and frame_id), so results can be matched to images.
std_msgs/Header header
UpperBody[] bodies
# When the node's callback got the image (header.stamp to received: the image's transport).
time received
# Milliseconds spent in detection (pyramid, cascade, NMS) and in orientation for this image.
float32 detect_ms
float32 pose_ms
