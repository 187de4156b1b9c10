#!/usr/bin/env bash
# Release build of the whole catkin workspace. Extra arguments go to catkin_make (e.g. a target):
#   scripts/build.sh [TARGET...] [--force-cmake]
set -euo pipefail
case "${1:-}" in -h | --help)
  awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"; exit 0 ;;
esac
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# A pyenv or virtualenv python3 earlier in PATH breaks catkin (No module named 'catkin_pkg').
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
WS="$ROOT/catkin_ws"
if [[ ! -e "$WS/src/CMakeLists.txt" ]]; then
  ln -sf /usr/share/catkin/cmake/toplevel.cmake "$WS/src/CMakeLists.txt"
fi
# One build of the workspace at a time: two catkin_make runs in one build folder corrupt it.
if [[ -z "${ASU_BUILD_LOCK_HELD:-}" ]] && command -v flock >/dev/null 2>&1; then
  export ASU_BUILD_LOCK_HELD=1
  exec flock "$WS/.build.lock" "$0" "$@"
fi
JOBS="${ASU_BUILD_JOBS:-2}"
cd "$WS"
catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON -j"$JOBS" "$@"
