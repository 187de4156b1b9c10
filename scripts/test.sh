#!/usr/bin/env bash
# The test command (README.md): installs what is missing (apt), builds in Release, builds the
# tests, then runs every gtest and rostest through ctest. Exits non-zero when any test fails.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
asu_usage_if_help "$@"

"$ROOT/scripts/setup.sh"
"$ROOT/scripts/build.sh"
# --force-cmake: the cached test environment (setup_cached.sh) only lists the devel python folder
# when it existed at configure time, which a first build creates; without it rostests cannot
# import generated messages.
"$ROOT/scripts/build.sh" --force-cmake tests
asu_source_ws
mkdir -p "$ROS_HOME"
cd "$WS/build"
# ctest gives the verdict (catkin_make run_tests exits 0 even when tests fail).
set +e
ctest --output-on-failure --timeout 600 "$@"
rc=$?
set -e
catkin_test_results "$WS/build/test_results" || rc=1
if ((rc != 0)); then echo "test.sh: FAILED" >&2; exit 1; fi
echo "test.sh: all tests passed"
