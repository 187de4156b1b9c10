#!/usr/bin/python3
"""The measuring half of scripts/bench_recording.sh (real-time mapping of a recording, issue #20).

bench_recording.py sample --out SAMPLES.json --root PID [--period-s 0.5]
    Runs during the whole run. Every --period-s it reads /proc/PID/stat (utime + stime, and for
    map_recording.sh its reaped children) of every descendant of --root, classified by program name
    (asu_fusion_node, asu_occupancy_node, ...), and /proc/stat (the whole machine). It also
    subscribes to /camera/rgb/camera_info (small, one per frame) and notes each frame's wall arrival
    against its stamp: the player's schedule. Writes SAMPLES.json on SIGINT or SIGTERM, or when
    --root has ended.

bench_recording.py collect --run OUT --samples SAMPLES.json --json FILE [--rate R] [--meta K=V ...]
    Reads what scripts/map_recording.sh left in OUT (summary.json, and run.bag for /diagnostics)
    and the samples, writes the figures as JSON (keys carry units) and prints a short table.
    Exit 0 when the run produced figures, 1 when it did not (no frames published, no statuses).

The player's lateness: each frame's wall arrival at the probe minus (stamp - first stamp) / rate,
less the smallest such offset (the earliest frame is "on time"); it includes the delivery to the
probe, so it is an upper bound (probe_wakeup_late_ms_max says how starved the probe was).

A player behind its schedule catches up in a burst (the schedule is absolute), so simulated
time races and the nodes get a flood of frames: losses downstream then stem from the player's
lateness. <group>_cpu_wait_cores is the time the group's threads were runnable but waited for a
core (/proc/PID/task/*/schedstat), in cores: how much the rest of the machine starved it.

"Lateness" counts for fusion and occupancy: frames a node dropped as stale (occupancy
~max_frame_age_s) plus frames it never received: published by the player but neither processed
nor dropped for another reason. A node that falls behind loses frames silently in its roscpp
subscriber queues (message_filters subscribers with queue ~sync_queue_size, 10, in asu_fusion,
~queue_size, 5, in asu_occupancy; the oldest message goes, no counter), so they appear only as
"not received", the way recording_report.py computes it (published - processed - dropped).
"""
import argparse
import json
import os
import signal
import sys
import time

import numpy as np

CLK_TCK = os.sysconf("SC_CLK_TCK")

# Program name (argv[0], or the script for interpreters) -> group in the figures.
GROUPS = {
    "asu_fusion_node": "fusion", "asu_occupancy_node": "occupancy",
    "asu_semantic_node": "semantic", "asu_rgbd_player": "player",
    "rosbag": "rosbag", "record": "rosbag", "asu_lcm_bridge": "lcm_bridge",
    "roscore": "roscore", "rosmaster": "roscore", "rosout": "roscore",
    "map_recording.sh": "map_recording", "bench_recording.py": "probe",
}
INTERPRETERS = ("python3", "python", "bash", "sh")


# ---------------------------------------------------------------------------------------- sample

def proc_table():
    """pid -> (ppid, utime+stime, cutime+cstime, group or None) for every readable process."""
    table = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                stat = f.read()
            with open("/proc/%s/cmdline" % entry, "rb") as f:
                argv = [a.decode(errors="replace") for a in f.read().split(b"\0") if a]
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()  # after "pid (comm) "
        ppid = int(fields[1])
        own = int(fields[11]) + int(fields[12])
        children = int(fields[13]) + int(fields[14])
        name = os.path.basename(argv[0]) if argv else ""
        if name in INTERPRETERS:
            rest = [a for a in argv[1:] if not a.startswith("-")]
            name = os.path.basename(rest[0]) if rest else name
        table[int(entry)] = (ppid, own, children, GROUPS.get(name))
    return table


def runqueue_wait_ns(pid):
    """Time the process's live threads spent runnable but waiting for a core (schedstat)."""
    total = 0
    try:
        for task in os.listdir("/proc/%d/task" % pid):
            try:
                with open("/proc/%d/task/%s/schedstat" % (pid, task)) as f:
                    total += int(f.read().split()[1])
            except (OSError, IndexError, ValueError):
                pass
    except OSError:
        pass
    return total


def descendants(table, root):
    kids = {}
    for pid, row in table.items():
        kids.setdefault(row[0], []).append(pid)
    out, todo = [], [root]
    while todo:
        pid = todo.pop()
        out.append(pid)
        todo.extend(kids.get(pid, []))
    return out


def machine_ticks():
    with open("/proc/stat") as f:
        values = [int(v) for v in f.readline().split()[1:]]
    idle = values[3] + values[4]  # idle + iowait
    return sum(values[:8]) - idle, sum(values[:8])


def sample(args):
    import rospy
    from sensor_msgs.msg import CameraInfo

    frames = []
    stop = [False]

    def on_signal(*_):
        stop[0] = True
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    rospy.init_node("bench_recording_probe", anonymous=True, disable_signals=True)
    rospy.Subscriber("/camera/rgb/camera_info", CameraInfo,
                     lambda m: frames.append((time.time(), m.header.stamp.to_sec())), queue_size=1000)
    samples = []
    due = time.time()
    while not stop[0]:
        t = time.time()
        wakeup_late_s = t - due  # how starved the probe itself is (its figures' error)
        table = proc_table()
        if args.root not in table:
            break
        procs = {}
        for pid in descendants(table, args.root):
            _, own, children, group = table[pid]
            if group:
                procs[str(pid)] = [group, own, children, runqueue_wait_ns(pid)]
        samples.append({"t": t, "wakeup_late_s": wakeup_late_s, "machine": machine_ticks(),
                        "procs": procs})
        due = t + args.period_s
        time.sleep(max(0.0, due - time.time()))
    with open(args.out + ".tmp", "w") as f:
        json.dump({"clk_tck": CLK_TCK, "frames": frames, "samples": samples}, f)
    os.replace(args.out + ".tmp", args.out)
    rospy.signal_shutdown("done")
    return 0


# --------------------------------------------------------------------------------------- collect

def stats_ms(values, prefix, out):
    """prefix_ms_p50 / _p95 / _max (None without values)."""
    a = np.asarray([v for v in values if v is not None], dtype=float)
    for name, q in (("p50", 50), ("p95", 95), ("max", 100)):
        out["%s_ms_%s" % (prefix, name)] = round(float(np.percentile(a, q)), 3) if a.size else None


def cpu_over_window(samples, clk_tck, t0, t1):
    """group -> cores used between the samples that bracket [t0, t1], and the window used."""
    times = [s["t"] for s in samples]
    i0 = max([i for i, t in enumerate(times) if t <= t0] or [0])
    i1 = min([i for i, t in enumerate(times) if t >= t1] or [len(times) - 1])
    if i1 <= i0:
        return {}, None, None
    dt = times[i1] - times[i0]
    first, last = samples[i0]["procs"], {}
    for s in samples[i0:i1 + 1]:  # a process that ended inside the window: its last reading
        last.update(s["procs"])
    used, waited = {}, {}
    for pid, (group, own, children, wait_ns) in last.items():
        before = first.get(pid, [group, 0, 0, 0])
        ticks = own - before[1]
        waited[group] = waited.get(group, 0) + max(0, wait_ns - before[3])
        if group == "map_recording":
            # The script's polls (rostopic, ...) as its reaped children; its subshells end up
            # there too, so only the script itself, running since the start, counts.
            if pid not in first:
                continue
            ticks += children - before[2]
        used[group] = used.get(group, 0) + ticks
    cores = {g: round(v / clk_tck / dt, 3) for g, v in used.items()}
    cores.update({g + "_wait": round(v / 1e9 / dt, 3) for g, v in waited.items()
                  if g != "map_recording"})
    (b0, a0), (b1, a1) = samples[i0]["machine"], samples[i1]["machine"]
    cores["machine_busy"] = round((b1 - b0) / clk_tck / dt, 3)
    return cores, times[i0], times[i1]


def cpu_totals(samples, clk_tck):
    """group -> CPU seconds of its processes over the run (their last reading)."""
    last = {}
    for s in samples:
        last.update(s["procs"])
    totals = {}
    for group, own, _, _ in last.values():
        totals[group] = totals.get(group, 0) + own
    return {g: round(v / clk_tck, 2) for g, v in totals.items()}


def read_diagnostics(bag_path, last_stamp_s=None):
    """'fusion' / 'occupancy' -> last value per key, and the per-period frame ages (ms) up to the
    period that holds the last frame (after it the player's clock, if it was behind, races to
    catch up, and a frame still queued looks seconds old in simulated time)."""
    import rosbag
    tasks = {": integration": "fusion", ": insertion": "occupancy"}
    last = {"fusion": {}, "occupancy": {}}
    ages = {"fusion": [], "occupancy": []}
    with rosbag.Bag(bag_path) as bag:
        for _, msg, t in bag.read_messages(topics=["/diagnostics"]):
            playing = last_stamp_s is None or t.to_sec() <= last_stamp_s + 1.5
            for st in msg.status:
                node = next((n for k, n in tasks.items() if st.name.endswith(k)), None)
                if node is None:
                    continue
                values = {kv.key: kv.value for kv in st.values}
                last[node] = values
                processed = values.get("rate_hz/integrated" if node == "fusion" else "rate_hz/inserted")
                if playing and processed is not None and float(processed) > 0:
                    ages[node].append(float(values.get("latency_ms/frame_age", "nan")))
    return last, ages


def player_schedule(frames, rate):
    """The player's lateness against its own schedule, seen by the probe's subscription."""
    out = {"probe_frames_received": len(frames)}
    if len(frames) < 2:
        return out
    wall = np.array([f[0] for f in frames])
    stamp = np.array([f[1] for f in frames])
    period_s = float(np.median(np.diff(stamp)))
    # Wall arrival minus the schedule (stamp offset / rate); the earliest frame defines "on time".
    offset = wall - (stamp - stamp[0]) / rate
    late_ms = (offset - offset.min()) * 1e3
    out["recording_frame_rate_hz"] = round(1.0 / period_s, 3) if period_s > 0 else None
    stats_ms(late_ms, "player_lateness", out)
    out["player_frames_late_over_one_period"] = int(np.sum(late_ms > 1e3 * period_s / rate))
    out["player_real_time_factor"] = round(float((stamp[-1] - stamp[0]) / (wall[-1] - wall[0])), 4)
    out["play_wall_s"] = round(float(wall[-1] - wall[0]), 2)
    return out


def collect(args):
    meta = dict(kv.split("=", 1) for kv in args.meta)
    result = {}
    for key, value in meta.items():
        for kind in (int, float, str):
            try:
                result[key] = value if key in ("commit", "date") else kind(value)
                break
            except ValueError:
                pass
    result["rate"] = args.rate
    ok = True
    summary = {}
    summary_path = os.path.join(args.run, "summary.json")
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            summary = json.load(f)
    else:
        print("bench_recording: no %s" % summary_path, file=sys.stderr)
        ok = False
    status = summary.get("player", {}).get("status", "")
    published = int(status.split()[1]) if status.startswith("finished: ") else None
    result["player_status"] = status or None
    result["player_frames_published"] = published
    if not published:
        ok = False

    probe = {"frames": [], "samples": [], "clk_tck": CLK_TCK}
    if os.path.exists(args.samples):
        with open(args.samples) as f:
            probe = json.load(f)
    else:
        print("bench_recording: no %s (no CPU or player figures)" % args.samples, file=sys.stderr)
    result.update(player_schedule(probe["frames"], args.rate))

    last_diag, ages = {"fusion": {}, "occupancy": {}}, {"fusion": [], "occupancy": []}
    bag_path = os.path.join(args.run, "run.bag")
    try:
        last_diag, ages = read_diagnostics(bag_path, probe["frames"][-1][1] if probe["frames"] else None)
    except Exception as e:  # a bag cut short still leaves the status figures
        print("bench_recording: %s: %s" % (bag_path, e), file=sys.stderr)
    for node, done, work in (("fusion", "frames_integrated", "integrate"),
                             ("occupancy", "frames_inserted", "insert")):
        s = summary.get(node, {})
        d = last_diag[node]
        processed = s.get(done)
        dropped = s.get("frames_dropped")
        result["%s_%s" % (node, done)] = processed
        result["%s_frames_dropped" % node] = dropped
        reasons = {k: int(v) for k, v in d.items() if k.startswith(("dropped/", "rejected/"))}
        for key, count in sorted(reasons.items()):
            result["%s_frames_%s" % (node, key.replace("/", "_"))] = count
        received = processed + dropped if processed is not None and dropped is not None else None
        result["%s_frames_received" % node] = received
        not_received = max(0, published - received) if published and received is not None else None
        result["%s_frames_not_received" % node] = not_received
        stale = reasons.get("dropped/stale_frame", 0)
        result["%s_frames_dropped_late" % node] = (not_received + stale
                                                   if not_received is not None else None)
        timing = s.get(work, {})
        for q, key in (("p50", "median_ms"), ("p95", "p95_ms"), ("max", "max_ms")):
            result["%s_%s_ms_%s" % (node, work, q)] = timing.get(key)
        a = [v for v in ages[node] if v == v]
        result["%s_frame_age_ms_mean_of_periods" % node] = round(float(np.mean(a)), 2) if a else None
        result["%s_frame_age_ms_max_of_periods" % node] = round(float(np.max(a)), 2) if a else None
    # The labelling of the room (recording_report.py): by geometry, and against the simulator's
    # ground truth when the recording has one.
    result["floor_plane_labelled_floor"] = summary.get("floor_plane_labelled_floor")
    result["wall_planes_labelled_wall"] = summary.get("wall_planes_labelled_wall")
    gt = summary.get("ground_truth") or {}
    result["labels_on_ground_truth_surface"] = gt.get("on_surface_fraction")
    result["label_accuracy_vs_ground_truth"] = gt.get("label_accuracy")
    by_class = gt.get("accuracy_by_true_class") or {}
    result["wall_accuracy_vs_ground_truth"] = by_class.get("wall")
    result["floor_accuracy_vs_ground_truth"] = by_class.get("floor")
    se = summary.get("semantic", {})
    result["semantic_updates"] = se.get("updates")
    result["semantic_tsdf_messages_received"] = se.get("tsdf_messages")
    result["semantic_blocks_pending_at_end"] = se.get("blocks_pending")
    for work in ("update", "latency"):
        t = se.get(work, {})
        for q, key in (("p50", "median_ms"), ("p95", "p95_ms"), ("max", "max_ms")):
            result["semantic_%s_ms_%s" % (work, q)] = t.get(key)

    frames = probe["frames"]
    if probe["samples"] and len(frames) >= 2:
        cores, w0, w1 = cpu_over_window(probe["samples"], probe["clk_tck"], frames[0][0], frames[-1][0])
        result["cpu_window_s"] = round(w1 - w0, 2) if w0 is not None else None
        for group in ("player", "fusion", "occupancy", "semantic", "rosbag", "lcm_bridge", "roscore",
                      "map_recording", "probe"):
            result["%s_cpu_cores" % group] = cores.get(group, 0.0 if cores else None)
            if group != "map_recording":
                result["%s_cpu_wait_cores" % group] = cores.get(group + "_wait")
        result["machine_cpu_cores_busy"] = cores.get("machine_busy")
        ours = sum(v for g, v in cores.items() if g != "machine_busy" and not g.endswith("_wait"))
        result["other_processes_cpu_cores"] = (round(cores["machine_busy"] - ours, 3)
                                               if "machine_busy" in cores else None)
        for group, secs in cpu_totals(probe["samples"], probe["clk_tck"]).items():
            if group != "map_recording":  # its polls show only once reaped: no total
                result["%s_cpu_s_total" % group] = secs
        late = [s["wakeup_late_s"] * 1e3 for s in probe["samples"] if w0 <= s["t"] <= w1]
        result["probe_wakeup_late_ms_max"] = round(max(late), 1) if late else None
    result["machine_cores"] = os.cpu_count()
    keeps = [result.get("fusion_frames_dropped_late"), result.get("occupancy_frames_dropped_late")]
    result["keeps_up"] = None if None in keeps else all(k == 0 for k in keeps)
    result["run_ok"] = ok

    with open(args.json, "w") as f:
        json.dump(result, f, indent=2, sort_keys=True)
    print_table(result)
    print("wrote %s" % args.json)
    return 0 if ok else 1


def print_table(r):
    def g(key, fmt="%s"):
        v = r.get(key)
        return "-" if v is None else fmt % v
    print("recording: %s frames, %s, %s Hz stamps, played at -r %s in %s s; load at start %s" % (
        g("frames"), g("format"), g("recording_frame_rate_hz", "%.1f"), g("rate"),
        g("play_wall_s"), g("loadavg_at_start")))
    print("labelling: floor plane labelled floor %s, wall planes labelled wall %s; against the "
          "ground truth: accuracy %s (walls %s, floor %s)" % (
              g("floor_plane_labelled_floor", "%.3f"), g("wall_planes_labelled_wall", "%.3f"),
              g("label_accuracy_vs_ground_truth", "%.3f"), g("wall_accuracy_vs_ground_truth", "%.3f"),
              g("floor_accuracy_vs_ground_truth", "%.3f")))
    row = "%-10s %9s %8s %9s %6s %6s %8s %8s %8s %6s %6s"
    print(row % ("node", "published", "received", "processed", "late", "other", "p50 ms", "p95 ms",
                 "max ms", "cores", "wait"))
    print(row % ("player", g("player_frames_published"), "", "", g("player_frames_late_over_one_period"),
                 "", g("player_lateness_ms_p50", "%.1f"), g("player_lateness_ms_p95", "%.1f"),
                 g("player_lateness_ms_max", "%.1f"), g("player_cpu_cores", "%.2f"),
                 g("player_cpu_wait_cores", "%.2f")))
    for node, done, work in (("fusion", "frames_integrated", "integrate"),
                             ("occupancy", "frames_inserted", "insert")):
        dropped = r.get("%s_frames_dropped" % node)
        stale = r.get("%s_frames_dropped_stale_frame" % node, 0)
        print(row % (node, g("player_frames_published"), g("%s_frames_received" % node),
                     g("%s_%s" % (node, done)), g("%s_frames_dropped_late" % node),
                     "-" if dropped is None else dropped - stale,
                     g("%s_%s_ms_p50" % (node, work), "%.1f"), g("%s_%s_ms_p95" % (node, work), "%.1f"),
                     g("%s_%s_ms_max" % (node, work), "%.1f"), g("%s_cpu_cores" % node, "%.2f"),
                     g("%s_cpu_wait_cores" % node, "%.2f")))
    print(row % ("semantic", "", g("semantic_tsdf_messages_received"), g("semantic_updates"), "", "",
                 g("semantic_update_ms_p50", "%.0f"), g("semantic_update_ms_p95", "%.0f"),
                 g("semantic_update_ms_max", "%.0f"), g("semantic_cpu_cores", "%.2f"),
                 g("semantic_cpu_wait_cores", "%.2f")))
    print("player: late = frames more than one period behind its schedule, times = lateness; "
          "fusion, occupancy: late = stale + never received, times = integrate / insert; semantic: "
          "per update. cores = CPU used while playing, wait = runnable but waiting for a core.")
    print("machine while playing: %s of %s cores busy, %s by other processes; keeps up: %s" % (
        g("machine_cpu_cores_busy", "%.2f"), g("machine_cores"), g("other_processes_cpu_cores", "%.2f"),
        g("keeps_up")))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("sample")
    s.add_argument("--out", required=True)
    s.add_argument("--root", type=int, required=True)
    s.add_argument("--period-s", type=float, default=0.5)
    c = sub.add_parser("collect")
    c.add_argument("--run", required=True)
    c.add_argument("--samples", required=True)
    c.add_argument("--json", required=True)
    c.add_argument("--rate", type=float, default=1.0)
    c.add_argument("--meta", nargs="*", default=[], help="KEY=VALUE copied into the JSON")
    args = ap.parse_args()
    return sample(args) if args.command == "sample" else collect(args)


if __name__ == "__main__":
    sys.exit(main())
