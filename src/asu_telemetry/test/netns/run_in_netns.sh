#!/bin/sh
# run_in_netns.sh route|no-route COMMAND [ARGS...]
# Runs COMMAND inside a new, private network namespace with only the loopback interface up, so
# nothing here ever changes the host's network. "route" also turns on multicast on lo and adds the
# route 239.0.0.0/8 via lo that LCM's udpm:// provider needs; "no-route" leaves it out (LCM cannot
# start). COMMAND sees ASU_TELEMETRY_IN_NETNS=<mode>. Exits 77 when this machine does not permit
# `unshare -n` (neither as root nor through a user namespace): callers skip their test.
set -eu
mode=$1
shift
case "$mode" in route|no-route) ;; *) echo "run_in_netns.sh: mode must be route or no-route" >&2; exit 2 ;; esac
if unshare -n true 2>/dev/null; then
  flags="-n"
elif unshare -r -n true 2>/dev/null; then
  flags="-r -n"
else
  echo "run_in_netns.sh: unshare -n is not permitted here (needs root or unprivileged user namespaces)" >&2
  exit 77
fi
export ASU_TELEMETRY_IN_NETNS="$mode" ROS_IP=127.0.0.1
unset ROS_HOSTNAME
# shellcheck disable=SC2086
exec unshare $flags sh -c '
  set -e
  ip link set lo up
  if [ "$0" = route ]; then
    ip link set lo multicast on
    ip route add 239.0.0.0/8 dev lo
  fi
  exec "$@"' "$mode" "$@"
