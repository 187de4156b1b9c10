# Shared by the scripts: paths, a clean PATH for catkin, ROS networking on loopback, and a
# process registry so that everything started is stopped by PID on exit.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WS="$ROOT/catkin_ws"
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
export ROS_MASTER_URI="${ROS_MASTER_URI:-http://127.0.0.1:11311}"
export ROS_IP="${ROS_IP:-127.0.0.1}"
export ROS_HOME="${ROS_HOME:-$ROOT/out/ros_home}"
export ROSCONSOLE_FORMAT='[${severity}] [${node}] ${message}'

ASU_PIDS=()

asu_source_ws() {
  if [[ ! -f "$WS/devel/setup.bash" ]]; then
    echo "$(basename "$0"): the workspace is not built: run scripts/build.sh first" >&2
    exit 1
  fi
  set +u
  # shellcheck disable=SC1091
  source "$WS/devel/setup.bash"
  set -u
}

# asu_start NAME LOGFILE CMD...: starts CMD in the background, remembers its PID.
asu_start() {
  local name="$1" log="$2"
  shift 2
  "$@" >"$log" 2>&1 &
  ASU_PIDS+=($!)
  echo "started $name (pid $!), log: $log"
}

asu_stop_all() {
  local pid
  for ((i = ${#ASU_PIDS[@]} - 1; i >= 0; i--)); do
    pid=${ASU_PIDS[i]}
    kill -INT "$pid" 2>/dev/null || true
  done
  for pid in "${ASU_PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  ASU_PIDS=()
}

# Starts a roscore on ROS_MASTER_URI unless one answers already.
asu_start_roscore() {
  if rostopic list >/dev/null 2>&1; then
    echo "roscore already running at $ROS_MASTER_URI"
    return
  fi
  local port="${ROS_MASTER_URI##*:}"
  asu_start roscore "$1" roscore -p "${port%/}"
  for _ in $(seq 100); do rostopic list >/dev/null 2>&1 && return; sleep 0.2; done
  echo "roscore did not come up (see $1)" >&2
  exit 1
}

# asu_usage_if_help "$@": with -h or --help first, prints the calling script's header comment (the
# lines after the shebang up to the first line that is not a comment) on stdout and exits 0.
asu_usage_if_help() {
  case "${1:-}" in -h | --help) ;; *) return 0 ;; esac
  awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"
  exit 0
}
