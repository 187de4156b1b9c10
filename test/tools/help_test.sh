#!/usr/bin/env bash
# Every command-line tool of the workspace answers --help with its usage on stdout and exit 0
# (issue #20). Run by ctest (test/CMakeLists.txt) after a build: DEVEL is the devel space, ROOT the
# repository. A tool missing from the build fails the test: the list is the set we ship.
set -u
DEVEL="$1"
ROOT="$2"
tools=(
  asu_sim/asu_scene_tool asu_sim/asu_sim_bench
  asu_fusion/asu_volume_tool
  asu_eval/asu_semantic_dataset asu_eval/asu_semantic_image_dataset asu_eval/asu_semantic_bench
  asu_eval/asu_semantic_object_sweep
  asu_telemetry/asu_monitor asu_telemetry/asu_report asu_telemetry/asu_synthetic_run
  asu_telemetry/asu_telemetry_bench asu_telemetry/plot_report.py
  asu_bench/asu_mapping_bench asu_bench/asu_planner_bench asu_bench/asu_exploration_run
  asu_bench/asu_bench asu_bench/bench_report.py asu_bench/bench_snapshot.py
  asu_recordings/asu_rgbd_player asu_recordings/asu_save_labelled_surface
  asu_recordings/asu_sim_recording asu_recordings/recording_report.py
)
scripts=(demo.sh test.sh build.sh setup.sh map_recording.sh train_semantic.sh bench_semantic.sh bench_mapping.sh
  bench_planner.sh bench_sim.sh bench_exploration.sh bench_snapshot.sh bench_recording.sh bench_recording.py
  train_image.sh)
failed=0
check() {  # check NAME WORD CMD...: exit 0, and WORD (the tool's name, or "") on stdout
  local name="$1" word="$2" out rc
  shift 2
  out=$(timeout 20 "$@" --help 2>/dev/null </dev/null)
  rc=$?
  if ((rc != 0)); then
    echo "FAIL $name --help: exit $rc"; failed=1
  elif ((${#out} < 20)) || ! grep -qF -- "$word" <<<"$out"; then
    echo "FAIL $name --help: no usage on stdout"; failed=1
  else
    echo "ok   $name"
  fi
}
for t in "${tools[@]}"; do
  exe="$DEVEL/lib/$t"
  if [[ ! -x "$exe" ]]; then echo "FAIL $t: not built ($exe)"; failed=1; continue; fi
  check "$t" "$(basename "$t" .py)" "$exe"
done
for s in "${scripts[@]}"; do
  [[ -x "$ROOT/scripts/$s" ]] || { echo "FAIL scripts/$s: missing"; failed=1; continue; }
  check "scripts/$s" "" "$ROOT/scripts/$s"
done
exit $failed
