#!/usr/bin/env python3
"""The run report of scripts/map_recording.sh, from what the run left in its output folder.

recording_report.py OUT [--max-z-m 1.9] [--ground-truth GT.ply --T-world-gt 'x y z qx qy qz qw']

Reads OUT/labelled_surface.ply (asu_save_labelled_surface), OUT/class_shares.json, OUT/run.bag
(the nodes' status topics and the player's status) and OUT/player_info.json (the player's map
frame), and writes:
  OUT/summary.json   figures for scripts (keys carry units)
  OUT/summary.md     class shares, per-node frames / drops / timing, the player's counts
  OUT/labelled_map.png  top-down map of the labelled surface: per 5 cm column the class of the
                     highest labelled voxel below --max-z-m (so that a ceiling does not hide the
                     room), in the catalog's class colours
With a ground truth (a recording written by asu_sim_recording: its ground_truth.ply, voxels of
the simulator's map, and the T_world_map of its sim_sequence.txt) the labelled voxels are compared
with it through T_gt_map = (T_map_world T_world_gt)^-1: the share of labelled voxels on a
ground-truth surface voxel (at it or one of its 26 neighbours) checks poses, depth scale and floor
fit together; the share of those with the ground truth's class (the voxel's own, else a
neighbour's) is the labelling accuracy.
Two figures need no ground truth (room_planes.py beside this script has their definitions): the
share labelled floor of the surface voxels on the floor plane (horizontal, within 5 cm of the
map's z = 0; only when the player fitted the floor or was given the map frame), and the share
labelled wall of the voxels on the large vertical planes that bound the room (found without
labels); summary.json has both (floor_plane_labelled_floor, wall_planes_labelled_wall, None when
there is no floor or no such plane) with their counts and the planes under room_planes.
Exit 0 when everything was written, 1 when an input was missing (what could be done is done).
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))  # room_planes.py, installed beside
import room_planes  # noqa: E402


def percentile(values, q):
    return float(np.percentile(np.asarray(values, dtype=float), q)) if values else None


def timing(values):
    if not values:
        return {"count": 0}
    return {"count": len(values), "median_ms": percentile(values, 50),
            "p95_ms": percentile(values, 95), "max_ms": float(max(values))}


def read_bag(path):
    """Per node: the last status and the per-frame / per-update times."""
    import rosbag  # python3-rosbag, Debian's
    out = {"fusion": {}, "occupancy": {}, "semantic": {}, "player": {}}
    fusion_ms, occ_ms, sem_ms, sem_latency = [], [], [], []
    last_fused = last_inserted = last_update = 0  # counts start at 0: the first real sample is 1
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages(
                topics=["/fusion_status", "/occupancy_status", "/semantic/status", "/player/status"]):
            if topic == "/fusion_status":
                if msg.frames_integrated > last_fused:
                    last_fused = msg.frames_integrated
                    fusion_ms.append(msg.integrate_ms_last)
                out["fusion"] = {"frames_integrated": msg.frames_integrated,
                                 "frames_dropped": msg.frames_dropped, "blocks": msg.num_blocks,
                                 "last_error": msg.last_error}
            elif topic == "/occupancy_status":
                if msg.frames_inserted > last_inserted:
                    last_inserted = msg.frames_inserted
                    occ_ms.append(msg.insert_ms_last)
                out["occupancy"] = {"frames_inserted": msg.frames_inserted,
                                    "frames_dropped": msg.frames_dropped,
                                    "occupied_voxels": msg.num_occupied, "last_error": msg.last_error}
            elif topic == "/semantic/status":
                if msg.update_count > last_update:
                    last_update = msg.update_count
                    sem_ms.append(msg.total_ms)
                    sem_latency.append(msg.latency_ms)
                out["semantic"] = {"updates": msg.update_count, "tsdf_messages": msg.tsdf_messages,
                                   "rejected_messages": msg.rejected_messages,
                                   "rejected_blocks": msg.rejected_blocks,
                                   "blocks_pending": msg.blocks_pending,
                                   "surface_voxels": msg.surface_voxels}
            else:
                out["player"] = {"status": msg.data}
    out["fusion"]["integrate"] = timing(fusion_ms)
    out["occupancy"]["insert"] = timing(occ_ms)
    out["semantic"]["update"] = timing(sem_ms)
    out["semantic"]["latency"] = timing(sem_latency)
    return out


def read_labelled_ply(path):
    """The layout asu_recordings' SaveLabelledPly writes; returns the vertex array and class names."""
    with open(path, "rb") as f:
        header, names, count = [], {}, None
        while True:
            line = f.readline().decode("ascii", "replace").rstrip("\n")
            if not line and not header:
                raise ValueError(path + ": empty file")
            header.append(line)
            if line.startswith("comment class "):
                _, _, cid, name = line.split(" ", 3)
                names[int(cid)] = name
            elif line.startswith("element vertex "):
                count = int(line.split()[2])
            elif line == "end_header":
                break
            if len(header) > 200:
                raise ValueError(path + ": no end_header")
        dtype = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("r", "u1"), ("g", "u1"),
                          ("b", "u1"), ("cls", "<u2"), ("conf", "<f4")])
        data = np.frombuffer(f.read(), dtype=dtype, count=count)
    return data, names


def quat_matrix(x, y, z, qx, qy, qz, qw):
    n = np.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    qx, qy, qz, qw = qx / n, qy / n, qz / n, qw / n
    T = np.eye(4)
    T[:3, :3] = [[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
                 [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
                 [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]]
    T[:3, 3] = [x, y, z]
    return T


def compare_ground_truth(points, names, gt_path, T_map_world, T_world_gt):
    """Labelled voxels against asu_sim's ground-truth voxels (see the module doc)."""
    with open(gt_path, "rb") as f:
        voxel, count = None, None
        while True:
            line = f.readline().decode("ascii", "replace").strip()
            if line.startswith("comment voxel_size_m "):
                voxel = float(line.split()[2])
            elif line.startswith("element voxel "):
                count = int(line.split()[2])
            elif line == "end_header" or not line and count is not None:
                break
        dtype = np.dtype([("x", "<i4"), ("y", "<i4"), ("z", "<i4"), ("cls", "<u2"), ("inst", "<u2")])
        gt = np.frombuffer(f.read(), dtype=dtype, count=count)
    gt_class = {}
    for x, y, z, c in zip(gt["x"].tolist(), gt["y"].tolist(), gt["z"].tolist(), gt["cls"].tolist()):
        gt_class[(x, y, z)] = c
    T_gt_map = np.linalg.inv(T_map_world @ T_world_gt)
    p = np.stack([points["x"], points["y"], points["z"], np.ones(len(points))], axis=1) @ T_gt_map.T
    idx = np.floor(p[:, :3] / voxel).astype(int)
    offsets = [(dx, dy, dz) for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)]
    offsets.sort(key=lambda o: abs(o[0]) + abs(o[1]) + abs(o[2]))
    on_surface = correct = 0
    per_class = {}
    for (ix, iy, iz), label in zip(idx.tolist(), points["cls"].tolist()):
        found = None
        for dx, dy, dz in offsets:
            found = gt_class.get((ix + dx, iy + dy, iz + dz))
            if found is not None:
                break
        if found is None:
            continue
        on_surface += 1
        name = names.get(found, str(found))
        stats = per_class.setdefault(name, [0, 0])
        stats[0] += 1
        if found == label:
            correct += 1
            stats[1] += 1
    n = len(points)
    return {"labelled_voxels": n, "on_ground_truth_surface": on_surface,
            "on_surface_fraction": on_surface / n if n else 0.0,
            "label_accuracy": correct / on_surface if on_surface else 0.0,
            "accuracy_by_true_class": {k: v[1] / v[0] for k, v in per_class.items()},
            "ground_truth_voxels": int(count)}


def draw_map(points, names, shares, max_z_m, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch
    voxel = 0.05
    pts = points[points["z"] < max_z_m]
    fig, ax = plt.subplots(figsize=(8, 8), dpi=100)
    if len(pts):
        ix = np.floor(pts["x"] / voxel).astype(int)
        iy = np.floor(pts["y"] / voxel).astype(int)
        x0, y0 = ix.min(), iy.min()
        w, h = ix.max() - x0 + 1, iy.max() - y0 + 1
        img = np.full((h, w, 3), 255, dtype=np.uint8)
        order = np.argsort(pts["z"])  # higher voxels drawn last, so they win their column
        rgb = np.stack([pts["r"], pts["g"], pts["b"]], axis=1)
        img[iy[order] - y0, ix[order] - x0] = rgb[order]
        ax.imshow(img, origin="lower", interpolation="nearest",
                  extent=(x0 * voxel, (x0 + w) * voxel, y0 * voxel, (y0 + h) * voxel))
        handles = []
        for cid in sorted(set(int(c) for c in np.unique(pts["cls"]))):
            sel = pts[pts["cls"] == cid][0]
            colour = (sel["r"] / 255.0, sel["g"] / 255.0, sel["b"] / 255.0)
            share = shares.get(names.get(cid, str(cid)), {}).get("share", 0.0)
            handles.append(Patch(color=colour, label="%s %.1f%%" % (names.get(cid, cid), 100 * share)))
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    else:
        ax.text(0.5, 0.5, "no labelled voxel below %.1f m" % max_z_m, ha="center", transform=ax.transAxes)
    ax.set_xlabel("x (m, map)")
    ax.set_ylabel("y (m, map)")
    ax.set_aspect("equal")
    ax.set_title("labelled surface, top-down (highest voxel below %.1f m)" % max_z_m)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def fmt_timing(t):
    if not t.get("count"):
        return "none"
    return "%d, median %.1f ms, p95 %.1f ms, max %.1f ms" % (
        t["count"], t["median_ms"], t["p95_ms"], t["max_ms"])


def room_figure_lines(room):
    """summary.md's section on the two figures that need no ground truth (room_planes.py)."""
    lines = ["## Floor and walls by geometry (no ground truth needed)", ""]
    share = room["floor_plane_labelled_floor"]
    if share is None:
        lines.append("- Floor plane: no figure: %s%s." % (
            room["floor_source"], ", no horizontal voxel at z = 0" if room["floor_source"].startswith(
                ("fitted", "given")) else ""))
    else:
        lines.append("- Floor plane (horizontal surface voxels within %.0f cm of z = 0): %.1f%% of %d "
                     "labelled floor; floor %s." % (100 * room["settings"]["floor_band_m"], 100 * share,
                                                    room["floor_plane_voxels"], room["floor_source"]))
    walls, others = room["wall_planes"], room["vertical_planes_not_bounding"]
    if room["wall_planes_labelled_wall"] is None:
        lines.append("- Wall planes: no figure: no large vertical plane bounds the map (%d large "
                     "ones with the map on both sides)." % len(others))
    else:
        lines.append("- Wall planes (large vertical planes that bound the room): %.1f%% of %d voxels "
                     "labelled wall, on %d planes (%.1f m^2); %d large vertical planes with the map "
                     "on both sides left out." % (
                         100 * room["wall_planes_labelled_wall"], room["wall_plane_voxels"], len(walls),
                         sum(p["area_m2"] for p in walls), len(others)))
        lines += ["", "| wall plane normal (into the room) | offset | area | width x height | voxels "
                  "| labelled wall |", "|---|---:|---:|---:|---:|---:|"]
        for p in walls:
            lines.append("| %.3f %.3f | %.2f m | %.1f m^2 | %.1f x %.1f m | %d | %.1f%% |" % (
                p["normal"][0], p["normal"][1], p["offset_m"], p["area_m2"], p["width_m"],
                p["height_m"], p["voxels"], 100 * p["labelled_wall"]))
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--max-z-m", type=float, default=1.9)
    ap.add_argument("--ground-truth", help="asu_sim ground_truth.ply of the recording")
    ap.add_argument("--T-world-gt", help="the ground truth's frame in the recording's world: x y z qx qy qz qw")
    args = ap.parse_args()
    out, ok = args.out, True
    summary = {}
    info_path = os.path.join(out, "player_info.json")
    if os.path.exists(info_path):
        with open(info_path) as f:
            summary["player_info"] = json.load(f)
    shares_path = os.path.join(out, "class_shares.json")
    shares = {}
    if os.path.exists(shares_path):
        with open(shares_path) as f:
            cs = json.load(f)
        shares = cs["classes"]
        summary["labelled_voxels"] = cs["voxels"]
        summary["class_shares"] = {k: v["share"] for k, v in shares.items()}
    else:
        print("recording_report: no %s" % shares_path, file=sys.stderr)
        ok = False
    bag_path = os.path.join(out, "run.bag")
    if os.path.exists(bag_path):
        try:
            summary.update(read_bag(bag_path))
        except Exception as e:  # a bag cut short by a killed recorder still reports what it can
            print("recording_report: %s: %s" % (bag_path, e), file=sys.stderr)
            ok = False
    else:
        print("recording_report: no %s" % bag_path, file=sys.stderr)
        ok = False
    ply_path = os.path.join(out, "labelled_surface.ply")
    if os.path.exists(ply_path):
        points, names = read_labelled_ply(ply_path)
        draw_map(points, names, shares, args.max_z_m, os.path.join(out, "labelled_map.png"))
        room = room_planes.room_figures(np.stack([points["x"], points["y"], points["z"]], axis=1),
                                        points["cls"], names, summary.get("player_info"))
        summary["floor_plane_labelled_floor"] = room["floor_plane_labelled_floor"]
        summary["wall_planes_labelled_wall"] = room["wall_planes_labelled_wall"]
        summary["room_planes"] = room
        if args.ground_truth and "player_info" in summary:
            T_map_world = quat_matrix(*summary["player_info"]["T_map_world"])
            T_world_gt = quat_matrix(*[float(v) for v in args.T_world_gt.split()])
            summary["ground_truth"] = compare_ground_truth(points, names, args.ground_truth,
                                                           T_map_world, T_world_gt)
    else:
        print("recording_report: no %s: no labelled_map.png" % ply_path, file=sys.stderr)
        ok = False
    lines = ["# Recording mapped: %s" % summary.get("recording", os.path.abspath(out)), ""]
    if "player" in summary:
        lines += ["Player: %s" % summary["player"].get("status", "no status"), ""]
    if "player_info" in summary:
        pi = summary["player_info"]
        lines += ["Recording: %s. Map frame: %s%s%s. T_map_world (x y z qx qy qz qw): %s" % (
            pi["recording"], pi["map_source"], " (%s)" % pi["floor_message"] if pi["floor_message"] else "",
            "; %s" % pi["wall_message"] if pi.get("wall_message") else "",
            " ".join("%.4f" % v for v in pi["T_map_world"])), ""]
    if "ground_truth" in summary:
        g = summary["ground_truth"]
        lines += ["Against the simulator's ground truth (%d voxels): %.1f%% of the labelled voxels lie on "
                  "a ground-truth surface voxel (or next to one); %.1f%% of those have its class." % (
                      g["ground_truth_voxels"], 100 * g["on_surface_fraction"], 100 * g["label_accuracy"]),
                  "By true class: " + ", ".join("%s %.0f%%" % (k, 100 * v) for k, v in
                                                sorted(g["accuracy_by_true_class"].items())), ""]
    lines += ["## Class shares of the labelled surface (%s voxels)" % summary.get("labelled_voxels", "?"),
              "", "| class | voxels | share |", "|---|---:|---:|"]
    for name, v in sorted(shares.items(), key=lambda kv: -kv[1]["voxels"]):
        lines.append("| %s | %d | %.1f%% |" % (name, v["voxels"], 100 * v["share"]))
    if "room_planes" in summary:
        lines += [""] + room_figure_lines(summary["room_planes"])
    lines += ["", "Top-down map: labelled_map.png. Files: mesh.ply, map.bt, labelled_surface.ply.", "",
              "## Nodes", ""]
    fu, oc, se = summary.get("fusion", {}), summary.get("occupancy", {}), summary.get("semantic", {})
    # Frames the player published that a node neither processed nor dropped were lost in its
    # input queue (it could not keep up at this --rate).
    published = None
    status = summary.get("player", {}).get("status", "")
    if status.startswith("finished: "):
        published = int(status.split()[1])
    for node, done in ((fu, "frames_integrated"), (oc, "frames_inserted")):
        if node and published is not None:
            node["frames_not_received"] = max(0, published - node[done] - node["frames_dropped"])
    if fu:
        lines.append("- asu_fusion: %s frames integrated, %s dropped, %s not received%s; integration: %s" % (
            fu.get("frames_integrated"), fu.get("frames_dropped"), fu.get("frames_not_received", "?"),
            " (last error: %s)" % fu["last_error"] if fu.get("last_error") else "", fmt_timing(fu["integrate"])))
    if oc:
        lines.append("- asu_occupancy: %s frames inserted, %s dropped, %s not received%s; insertion: %s" % (
            oc.get("frames_inserted"), oc.get("frames_dropped"), oc.get("frames_not_received", "?"),
            " (last error: %s)" % oc["last_error"] if oc.get("last_error") else "", fmt_timing(oc["insert"])))
    if se:
        lines.append("- asu_semantic: %s updates from %s TSDF messages (%s rejected), %s blocks pending at "
                     "the end; update: %s; input-to-labels latency: %s" % (
                         se.get("updates"), se.get("tsdf_messages"), se.get("rejected_messages"),
                         se.get("blocks_pending"), fmt_timing(se["update"]), fmt_timing(se["latency"])))
    lines += ["", "Node health over the run, rates and gaps: report/report.md (asu_report).", ""]
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2, sort_keys=True)
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write("\n".join(lines))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
