#!/usr/bin/python3
"""PNG plots of an ASU run for asu_report, headless (matplotlib's Agg backend, no display).

Reads the series.json asu_report exported from the LCM log and, with --bag, the rosbag of the run
(python3-rosbag): the bag's topic rates and gaps, and map layers the LCM log lacks (the last
obstacle_map, the robot's path from ground_truth/odom). Writes progress.png (the referee's score
when the log has one, else the planner's own figures), planner.png (with a referee: the planner's
known volume and remaining information), stage_times.png, rates.png, map.png (and bag_rates.png
with a bag) into --out, and plots.json listing what was written, the bag's figures and any error,
which asu_report puts into report.md.
"""
import argparse
import json
import math
import os
import sys

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 100


def save(fig, out_dir, name, written):
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    written.append(name)


def plot_planner(s, out_dir, written, name, title):
    """Distance travelled and the planner's own figures (known volume, remaining information)."""
    fig, axes = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    pose = s["pose"] if s["pose"]["t_s"] else s["ground_truth"]
    t = np.asarray(pose["t_s"], dtype=float)
    if t.size > 1:
        xy = np.column_stack([pose["x_m"], pose["y_m"]])
        steps = np.hypot(*np.diff(xy, axis=0).T)
        steps[steps > 1.0] = 0.0  # resets, as asu_report counts them
        axes[0].plot(t, np.concatenate([[0.0], np.cumsum(steps)]), color="tab:blue")
    axes[0].set_ylabel("distance (m)")
    known = s["known_volume"]
    if known["t_s"]:
        axes[1].plot(known["t_s"], 100.0 * np.asarray(known["fraction"]), color="tab:green")
    axes[1].set_ylabel("known volume\n(% of the planner's\nbounding box)")
    # The planner's total and the maps' entropies differ by orders of magnitude: two panels.
    if s["planner_entropy"]["t_s"]:
        axes[2].plot(s["planner_entropy"]["t_s"], s["planner_entropy"]["nats"],
                     color="tab:blue")
    axes[2].set_ylabel("remaining information\n(planner: weighted\nentropy + frontier, nats)")
    for key, label, color in (("occupancy_entropy", "occupancy map", "tab:orange"),
                              ("semantic_entropy", "semantic map", "tab:green")):
        if s[key]["t_s"]:
            axes[3].plot(s[key]["t_s"], s[key]["nats"], label=label, color=color)
    axes[3].set_ylabel("occupancy / semantic\nentropy of the maps\n(nats)")
    axes[3].set_xlabel("simulated time (s)")
    if axes[3].lines:
        axes[3].legend(loc="upper left", fontsize="small")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        if not ax.lines:
            ax.text(0.5, 0.5, "no data in the log", transform=ax.transAxes, ha="center", va="center")
    fig.suptitle(title)
    save(fig, out_dir, name, written)


def plot_referee(ref, out_dir, written):
    """The referee's score against simulated time (left) and distance travelled (right)."""
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharey="row")
    for col, (x, xlabel) in enumerate(((ref["t_s"], "simulated time (s)"),
                                       (ref["distance_m"], "distance travelled (m, referee)"))):
        ax = axes[0][col]
        ax.plot(x, 100.0 * np.asarray(ref["observed_fraction"]), color="tab:blue",
                label="observed")
        ax.plot(x, 100.0 * np.asarray(ref["correct_fraction"]), color="tab:green",
                label="labelled correctly")
        ax.plot(x, 100.0 * np.asarray(ref["voxel_accuracy"]), "--", color="tab:gray",
                label="voxel accuracy (of the observed)")
        ax.set_ylim(0.0, 100.0)
        ax = axes[1][col]
        ax.step(x, ref["objects_identified"], where="post", color="tab:purple", label="identified")
        ax.plot(x, ref["objects_total"], ":", color="black", label="in the scene")
        ax.set_xlabel(xlabel)
        for a in axes[:, col]:
            a.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("% of the observable\nground-truth surface voxels")
    axes[1][0].set_ylabel("objects")
    axes[0][1].legend(loc="lower right", fontsize="small")
    axes[1][1].legend(loc="lower right", fontsize="small")
    fig.suptitle("Run progress: the referee's score against the ground truth")
    save(fig, out_dir, "progress.png", written)


def plot_progress(s, out_dir, written):
    """progress.png: the referee's score when the log has it, else the planner's own figures."""
    ref = s.get("referee") or {"t_s": []}
    if ref["t_s"]:
        plot_referee(ref, out_dir, written)
        plot_planner(s, out_dir, written, "planner.png",
                     "The planner's own figures (inputs of its decisions, not a score)")
    else:
        plot_planner(s, out_dir, written, "progress.png",
                     "Run progress: no referee in the log, the planner's own figures")


def plot_stages(s, out_dir, written):
    stages = [st for st in s["stages"] if st["ms"]]
    fig, ax = plt.subplots(figsize=(8, 0.5 * max(4, len(stages)) + 1))
    if stages:
        ax.boxplot([st["ms"] for st in stages], vert=False, whis=(5, 95), showfliers=True)
        ax.set_yticks(range(1, len(stages) + 1))
        ax.set_yticklabels([st["name"] for st in stages])
        ax.invert_yaxis()
    else:
        ax.text(0.5, 0.5, "no stage times in the log", transform=ax.transAxes, ha="center")
    ax.set_xlabel("time per cycle (ms); whiskers p5..p95")
    ax.grid(True, axis="x", alpha=0.3)
    ax.set_title("Time per stage")
    save(fig, out_dir, "stage_times.png", written)


def rate_curves(ax, named_times, duration_s, xlabel):
    """Messages per 1 s bin for each name -> times list; gaps show as drops to zero."""
    # Half-open 1 s bins [k, k + 1), the last one holding the final instant.
    edges = np.arange(0.0, math.floor(max(duration_s, 1.0)) + 2.0, 1.0)
    for name, times in named_times:
        if len(times) == 0:
            continue
        counts, _ = np.histogram(times, bins=edges)
        ax.step(edges[:-1], counts, where="post", label=name, linewidth=1.0)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("messages per second")
    ax.grid(True, alpha=0.3)
    if ax.lines:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")


def plot_rates(s, out_dir, written):
    fig, ax = plt.subplots(figsize=(10, 4.5))
    rate_curves(ax, [(c["name"], c["log_t_s"]) for c in s["channels"]], s["log_duration_s"],
                "log time (s)")
    ax.set_title("LCM channel rates")
    save(fig, out_dir, "rates.png", written)


def draw_grid(ax, grid):
    cells = np.asarray(grid["cells"], dtype=np.int16).reshape(grid["height"], grid["width"])
    img = np.full(cells.shape + (3,), 0.75)  # unknown: grey
    img[(cells >= 0) & (cells < 50)] = (1.0, 1.0, 1.0)  # free
    img[cells >= 50] = (0.1, 0.1, 0.1)  # occupied
    r = grid["resolution_m"]
    x0, y0 = grid["origin_x_m"], grid["origin_y_m"]
    ax.imshow(img, origin="lower", interpolation="nearest",
              extent=(x0, x0 + r * grid["width"], y0, y0 + r * grid["height"]))


def plot_map(s, bag_layers, out_dir, written):
    """Top-down map: occupancy grid, semantic objects in class colours, path, NBVs, collisions."""
    fig, ax = plt.subplots(figsize=(8, 8))
    grid = s["grid"] or bag_layers.get("grid")
    if grid:
        draw_grid(ax, grid)
    for pts in bag_layers.get("semantic_points", []):
        ax.scatter(pts["x"], pts["y"], s=1, c=[pts["rgb"]], marker="s", linewidths=0)
    seen = set()
    for o in s["objects"]:
        (x0, y0, _), (x1, y1, _) = o["box_min_m"], o["box_max_m"]
        color = tuple(c / 255.0 for c in o["rgb"])
        label = o["class_name"] if o["class_name"] not in seen else None
        seen.add(o["class_name"])
        ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor=color, alpha=0.6,
                                   edgecolor="black", linewidth=0.5, label=label))
    pose = s["pose"] if s["pose"]["x_m"] else (s["ground_truth"] if s["ground_truth"]["x_m"]
                                               else bag_layers.get("path", {"x_m": [], "y_m": []}))
    if pose["x_m"]:
        ax.plot(pose["x_m"], pose["y_m"], color="tab:blue", linewidth=1.5, label="robot path")
        ax.plot(pose["x_m"][0], pose["y_m"][0], "o", color="tab:blue", label="start")
    if s["path"] and s["path"]["x_m"]:
        ax.plot(s["path"]["x_m"], s["path"]["y_m"], "--", color="tab:orange", label="last plan")
    if s["nbvs"]:
        xs = [n["x_m"] for n in s["nbvs"]]
        ys = [n["y_m"] for n in s["nbvs"]]
        ax.quiver(xs, ys, [math.cos(n["yaw_rad"]) for n in s["nbvs"]],
                  [math.sin(n["yaw_rad"]) for n in s["nbvs"]], color="tab:red", scale=20,
                  width=0.004)
        ax.plot(xs, ys, "^", color="tab:red", label="next best views")
    if s["collisions"]:
        ax.plot([c["x_m"] for c in s["collisions"]], [c["y_m"] for c in s["collisions"]], "x",
                color="magenta", markersize=10, mew=2, label="collisions")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, map)")
    ax.set_ylabel("y (m, map)")
    ax.set_title("Top-down map")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")
    if not (grid or pose["x_m"] or s["objects"]):
        ax.text(0.5, 0.5, "no map, pose or objects in the log", transform=ax.transAxes,
                ha="center")
    save(fig, out_dir, "map.png", written)


def read_bag(path, out_dir, written):
    """Topic rates and gaps from the bag (bag time), plus map layers for the top-down map."""
    import rosbag  # python3-rosbag; imported here so plots work without it when no bag is given

    layers = {}
    topics = {}
    with rosbag.Bag(path) as bag:
        start, end = bag.get_start_time(), bag.get_end_time()
        info = bag.get_type_and_topic_info().topics
        for topic, tinfo in info.items():
            topics[topic] = {"topic": topic, "type": tinfo.msg_type, "times": []}
        last_grid, path_x, path_y, last_cloud = None, [], [], None
        for topic, msg, t in bag.read_messages():
            topics[topic]["times"].append(t.to_sec() - start)
            if topic.endswith("obstacle_map"):
                last_grid = msg
            elif topic.endswith("ground_truth/odom"):
                path_x.append(msg.pose.pose.position.x)
                path_y.append(msg.pose.pose.position.y)
            elif topic.endswith("semantic/cloud"):
                last_cloud = msg
    if last_grid is not None:
        o = last_grid.info.origin.position
        layers["grid"] = {"resolution_m": last_grid.info.resolution, "origin_x_m": o.x,
                          "origin_y_m": o.y, "width": last_grid.info.width,
                          "height": last_grid.info.height, "cells": list(last_grid.data)}
    if path_x:
        layers["path"] = {"x_m": path_x, "y_m": path_y}
    if last_cloud is not None:
        layers["semantic_points"] = semantic_points(last_cloud)
    summary = {"duration_s": end - start, "messages": sum(len(v["times"]) for v in topics.values()),
               "topics": []}
    for topic in sorted(topics):
        times = topics[topic]["times"]
        gaps = np.diff(times) if len(times) > 1 else np.zeros(0)
        i = int(np.argmax(gaps)) if gaps.size else 0
        span = times[-1] - times[0] if len(times) > 1 else 0.0
        summary["topics"].append({
            "topic": topic, "type": topics[topic]["type"], "messages": len(times),
            "rate_hz": (len(times) - 1) / span if span > 0 else 0.0,
            "max_gap_s": float(gaps[i]) if gaps.size else 0.0,
            "max_gap_at_s": float(times[i]) if gaps.size else 0.0})
    fig, ax = plt.subplots(figsize=(10, 4.5))
    rate_curves(ax, [(t, topics[t]["times"]) for t in sorted(topics)], end - start, "bag time (s)")
    ax.set_title("ROS topic rates (rosbag)")
    save(fig, out_dir, "bag_rates.png", written)
    return summary, layers


def semantic_points(cloud):
    """x, y and colour of the labelled voxels of a semantic/cloud message (asu_semantic)."""
    from sensor_msgs import point_cloud2

    groups = {}
    for x, y, rgb in point_cloud2.read_points(cloud, field_names=("x", "y", "rgb"),
                                              skip_nans=True):
        packed = int(np.frombuffer(np.float32(rgb).tobytes(), dtype=np.uint32)[0])
        key = ((packed >> 16) & 255, (packed >> 8) & 255, packed & 255)
        g = groups.setdefault(key, {"x": [], "y": [], "rgb": [c / 255.0 for c in key]})
        g["x"].append(x)
        g["y"].append(y)
    return list(groups.values())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--series", required=True, help="series.json written by asu_report")
    parser.add_argument("--out", required=True, help="folder for the PNGs and plots.json")
    parser.add_argument("--bag", help="rosbag of the run")
    args = parser.parse_args()
    with open(args.series) as f:
        series = json.load(f)
    written, errors, bag_summary, layers = [], [], None, {}
    if args.bag:
        try:
            bag_summary, layers = read_bag(args.bag, args.out, written)
        except Exception as e:  # a missing or corrupt bag must not cost the LCM plots
            errors.append("rosbag %s: %s" % (args.bag, e))
    for plot in (plot_progress, plot_stages, plot_rates):
        try:
            plot(series, args.out, written)
        except Exception as e:
            errors.append("%s: %s" % (plot.__name__, e))
    try:
        plot_map(series, layers, args.out, written)
    except Exception as e:
        errors.append("plot_map: %s" % e)
    with open(os.path.join(args.out, "plots.json"), "w") as f:
        json.dump({"plots": written, "bag": bag_summary, "errors": errors}, f, indent=1)
    for e in errors:
        print("plot_report.py: " + e, file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
