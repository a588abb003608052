#!/usr/bin/env bash
# ctest driver of ros_node_test: a real roscore on a free port, ubd_node, then the test program
# publishing ../shared/data/sequences/vtest.avi. Exits 77 (ctest: skipped) when the video is absent.
# Usage: run_ros_node_test.sh NODE TEST MODELS_DIR SOURCE_DIR [MAX_FRAMES [ROS_PYTHON_DIR]]
# With ROS_PYTHON_DIR (the genpy messages), `rostopic echo` must decode one UpperBodies too.
# (UBD_SHARED_DIR overrides ../shared beside the checkout.)
set -euo pipefail
node=$1 test=$2 models=$3 src=$4 frames=${5:-0} pymsgs=${6:-}
shared=${UBD_SHARED_DIR:-$src/../shared}
video=$shared/data/sequences/vtest.avi
if [ ! -f "$video" ]; then
  echo "SKIPPED: $video is absent (../shared beside the checkout, or UBD_SHARED_DIR)"
  exit 77
fi
work=$(mktemp -d)
pids=()
cleanup() {
  # Each of our process groups (roscore with rosmaster and rosout, the node): SIGINT is ROS's
  # clean shutdown; whatever is left after 2 s is killed.
  for p in "${pids[@]}"; do kill -INT -- "-$p" 2>/dev/null || true; done
  for _ in $(seq 20); do
    alive=0
    for p in "${pids[@]}"; do kill -0 -- "-$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL -- "-$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOSTNAME=127.0.0.1 ROS_HOME=$work/ros ROS_LOG_DIR=$work/log
export PYTHONPATH=  # roscore is Debian's Python tool: keep it on the system Python's modules
setsid roscore -p "$port" > "$work/roscore.log" 2>&1 &
pids+=($!)
for _ in $(seq 300); do
  rosnode list > /dev/null 2>&1 && break
  sleep 0.1
done
rosnode list > /dev/null 2>&1 || { echo "roscore did not start"; cat "$work/roscore.log"; exit 1; }

setsid "$node" _model:="$models/acfinria.ubm" _pose_model:="$models/pose.ubm" _annotate:=true \
  _max_width:=768 _max_height:=576 _queue_size:=10 > "$work/node.log" 2>&1 &
pids+=($!)
if [ -n "$pymsgs" ]; then
  PYTHONPATH=$pymsgs setsid rostopic echo -n 1 /upper_bodies > "$work/echo.log" 2>&1 &
  pids+=($!)
  for _ in $(seq 100); do
    rosnode list 2>/dev/null | grep -q rostopic && break
    sleep 0.1
  done
fi
SECONDS=0
rc=0
"$test" "$video" "$models/acfinria.ubm" "$frames" || rc=$?
echo "ros_node_test took ${SECONDS} s"
# A clean shutdown of the node prints its allocation counts (ubd_node_counted).
kill -INT -- "-${pids[1]}" 2>/dev/null || true
for _ in $(seq 50); do
  kill -0 "${pids[1]}" 2>/dev/null || break
  sleep 0.1
done
echo "ubd_node log:"
cat "$work/node.log"
if [ -n "$pymsgs" ]; then
  for _ in $(seq 50); do
    grep -q orientation_name "$work/echo.log" && break
    sleep 0.1
  done
  if grep -q orientation_name "$work/echo.log"; then
    bodies=$(grep -c orientation_name "$work/echo.log")
    echo "rostopic echo decoded an UpperBodies message (genpy messages): $bodies bodies"
  else
    echo "FAILED: rostopic echo /upper_bodies printed:"
    cat "$work/echo.log"
    rc=1
  fi
fi
if grep -q "allocations on the callback thread" "$work/node.log" &&
  ! grep -q " 0 during ubd_detect" "$work/node.log"; then
  echo "FAILED: ubd_detect allocated in the node"
  rc=1
fi
exit $rc
