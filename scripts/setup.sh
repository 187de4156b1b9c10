#!/usr/bin/env bash
# Installs every dependency of the ASU workspace from Debian 12's own packages (apt only).
# Idempotent: packages already present are skipped by apt. Uses sudo when not run as root.
set -euo pipefail
case "${1:-}" in -h | --help)
  awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"; exit 0 ;;
esac

PACKAGES=(
  # build tools
  build-essential cmake pkg-config git
  # ROS 1 from Debian (catkin, roscpp, messages, rosbag, rostest, message_filters)
  ros-core-dev catkin rosbash python3-rostest python3-rosbag python3-roslaunch
  python3-rostopic python3-rosmsg python3-rosservice python3-rosnode python3-rosparam
  libtf2-ros-dev libtf2-eigen-dev libtf2-geometry-msgs-dev tf2-tools python3-tf2-ros topic-tools
  python3-rospy python3-std-msgs python3-sensor-msgs python3-nav-msgs python3-geometry-msgs
  python3-rosgraph-msgs python3-tf2-msgs python3-std-srvs python3-visualization-msgs
  python3-catkin-pkg python3-empy python3-yaml python3-numpy
  # core libraries
  libeigen3-dev libode-dev libsdformat-dev libassimp-dev libyaml-cpp-dev
  libopencv-dev nlohmann-json3-dev
  libpcl-dev libpcl-conversions-dev liboctomap-dev octomap-tools libmessage-filters-dev
  python3-venv
  # semantic network: training, ONNX export and its check against OpenCV DNN (CPU only)
  python3-torch python3-onnx python3-opencv
  # telemetry (asu_telemetry): LCM with lcm-gen, lcm-logger, lcm-logplayer; node health through
  # diagnostic_updater; report plots drawn headless by matplotlib
  liblcm-dev liblcm-bin libglib2.0-dev libdiagnostic-updater-dev python3-diagnostic-msgs
  python3-matplotlib
  # tests
  googletest libgtest-dev
  # tools used by the scripts
  procps iproute2 util-linux
)

SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "setup.sh: not root and sudo is missing: run as root or install sudo" >&2; exit 1; fi
fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "setup.sh: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "setup.sh: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get update; then
  echo "setup.sh: apt-get update failed: check the network access to the Debian mirrors" >&2; exit 1
fi
if ! $SUDO apt-get install -y --no-install-recommends "${missing[@]}"; then
  echo "setup.sh: apt-get install failed for: ${missing[*]}" >&2
  echo "setup.sh: this workspace needs Debian 12 (bookworm) with its main archive" >&2
  exit 1
fi
echo "setup.sh: done"
