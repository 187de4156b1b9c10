"""Plots of an asu_bench report (means over the generated scenes), headless (matplotlib's Agg).

Part of bench_report.py (the entry point): write_plots writes the FIGURES into plots/*.png,
byte-for-byte deterministic for the same runs.
"""
import math
import os

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bench_runs import first_reach  # noqa: E402

COLOURS = {"ours": "#d62728", "occupancy_only": "#2ca02c", "semantic_only": "#9467bd",
           "nearest_frontier": "#e377c2", "dijkstra": "#1f77b4", "fixed_forward": "#ff7f0e"}
EXTRA_COLOURS = ("#8c564b", "#7f7f7f", "#bcbd22", "#17becf")
DPI = 120


def colour(method):
    if method in COLOURS:
        return COLOURS[method]
    return EXTRA_COLOURS[sum(map(ord, method)) % len(EXTRA_COLOURS)]


def series(run, name):
    c = run.col
    gt = np.where(c["gt_voxels"] > 0, c["gt_voxels"], 1.0)
    if name == "correct":
        return c["correct_voxels"] / gt
    if name == "observed":
        return c["observed_voxels"] / gt
    if name == "objects":
        return c["objects_identified"] / np.where(c["objects_total"] > 0, c["objects_total"], 1.0)
    return c[name]


def mean_curve(group, xname, yname, points=200):
    """Mean over runs of y on a common x grid; a finished run holds its last value."""
    xmax = max(float(r.col[xname][-1]) for r in group)
    grid = np.linspace(0.0, xmax, points)
    ys = []
    for run in group:
        x, y = np.maximum.accumulate(run.col[xname]), series(run, yname)
        last = np.append(x[1:] != x[:-1], True)  # of equal x, the last row
        ys.append(np.interp(grid, x[last], np.nan_to_num(y[last])))
    return grid, np.mean(ys, axis=0)


def reach_curve(group, xname, levels=np.linspace(0.0, 1.0, 101)):
    """Mean over runs of the first x at each correct fraction level every run reaches."""
    top = min(float(series(r, "correct").max()) for r in group)
    levels = levels[levels <= top]
    xs = [[first_reach(r.col[xname], series(r, "correct"), f) for r in group] for f in levels]
    return levels, np.array([math.fsum(v) / len(v) for v in xs])


LABELS = {"distance_m": "distance travelled [m]", "time_s": "time [s]",
          "correct": "correctly labelled voxels (fraction of ground truth)",
          "observed": "observed voxels (fraction of ground truth)", "voxel_accuracy": "accuracy",
          "objects": "objects identified (fraction)", "entropy_nats": "total entropy [nats]"}


def panel(ax, groups, xname, yname, swapped=False):
    drawn = False
    for method, group in groups.items():
        if swapped:
            x, y = reach_curve(group, xname)
        else:
            x, y = mean_curve(group, xname, yname)
        if len(x):
            ax.plot(x, y, color=colour(method), label=method, linewidth=1.6)
            drawn = True
    ax.set_xlabel(LABELS["correct" if swapped else xname])
    ax.set_ylabel(LABELS[xname if swapped else yname])
    ax.grid(True, alpha=0.3)
    if drawn:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no runs", ha="center", va="center", transform=ax.transAxes)


FIGURES = (  # name, title, methods (None = all), panels (x, y, swapped)
    ("fig4_distance_time_vs_correct.png", "Scanning efficiency (paper Fig. 4)", None,
     (("distance_m", "correct", True), ("time_s", "correct", True))),
    ("fig4_correct_vs_distance.png", "Correctly labelled against distance (Fig. 4)", None,
     (("distance_m", "correct", False),)),
    ("fig4_correct_vs_time.png", "Correctly labelled against time (Fig. 4)", None,
     (("time_s", "correct", False),)),
    ("fig5_accuracy_objects_vs_distance.png", "Segmentation accuracy and objects (paper Fig. 5)",
     None, (("distance_m", "voxel_accuracy", False), ("distance_m", "objects", False))),
    ("fig6_entropy_ablation.png", "Entropy ablation (paper Fig. 6)",
     ("ours", "occupancy_only", "semantic_only"),
     (("distance_m", "correct", False), ("distance_m", "observed", False),
      ("distance_m", "entropy_nats", False))),
    ("fig7_field_vs_dijkstra.png", "Field-guided path against Dijkstra (paper Fig. 7)",
     ("ours", "dijkstra"), (("distance_m", "correct", False), ("time_s", "correct", False))),
)


def write_plots(runs, plots_dir):
    os.makedirs(plots_dir, exist_ok=True)
    generated = [r for r in runs if r.kind == "generated"]
    written = []
    for name, title, methods, panels in FIGURES:
        groups = {}
        for run in generated:
            if methods is None or run.method in methods:
                groups.setdefault(run.method, []).append(run)
        fig, axes = plt.subplots(1, len(panels), figsize=(5.0 * len(panels), 4.0), squeeze=False)
        for ax, (xname, yname, swapped) in zip(axes[0], panels):
            panel(ax, groups, xname, yname, swapped)
        scenes = len({r.scene for r in generated})
        fig.suptitle("%s\nmean over %d generated scene%s" % (title, scenes, "" if scenes == 1 else "s"),
                     fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(plots_dir, name), dpi=DPI, metadata={"Software": None})
        plt.close(fig)
        written.append(name)
    return written
