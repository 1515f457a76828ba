#!/usr/bin/python3
"""Plot error against run time and against hardware cost from `bumpsim bench accuracy --csv`.

    plot_pareto.py accuracy.csv --out FILE.png [--table] [--error total|shading]

One point per design and table width (float mode is the width "float"), its figures over the
scenes of the CSV: the error is the mean over the scenes of the mean pixel error (8-bit levels;
--error total: against the per-pixel ideal, the default; shading: against reference, the
design's own error without the interpolation of L and H), the run time the geometric mean over
the scenes of the host CPU seconds per frame, the cost the area of VRU + IU (mul32 areas, docs/cost_model.md). Left panel: error
against run time; right: error against area; the Pareto front of each (no other point both
faster or cheaper and more accurate) drawn as a line and its points labelled. --table prints
the front of each panel as a Markdown table (README, "Run time against error"), with
the worst share of pixels within 1 level over the scenes. Uses Debian's python3-matplotlib
(Agg backend); the PNG is written atomically (plot_sweep.save_atomically). Exit status 2 for
bad input.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_sweep  # noqa: E402  (save_atomically, and matplotlib on the Agg backend)

plt = plot_sweep.plt


class UserError(Exception):
    pass


def number(text, path, line, column):
    try:
        v = float(text)
    except ValueError:
        raise UserError("%s:%d: %s: '%s' is not a number" % (path, line, column, text))
    if not math.isfinite(v) or v < 0:
        raise UserError("%s:%d: %s: must be finite and >= 0" % (path, line, column))
    return v


def read_points(path, error):
    mean_col, within_col = error + "_mean", error + "_within_1"
    needed = ["design", "width", "scene", "seconds_per_frame", "area_mul32", mean_col, within_col,
              "multiplies_per_fragment", "rom_bits"]
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            missing = [c for c in needed if c not in (reader.fieldnames or [])]
            if missing:
                raise UserError("%s: missing column(s) %s" % (path, ", ".join(missing)))
            groups = {}
            for line, r in enumerate(reader, start=2):
                key = (r["design"], r["width"])
                g = groups.setdefault(key, {"seconds": [], "error": [], "within": [], "area": 0.0,
                                            "multiplies": 0.0, "rom_bits": 0.0})
                g["seconds"].append(number(r["seconds_per_frame"], path, line, "seconds_per_frame"))
                g["error"].append(number(r[mean_col], path, line, mean_col))
                g["within"].append(number(r[within_col], path, line, within_col))
                g["area"] = number(r["area_mul32"], path, line, "area_mul32")
                g["multiplies"] = number(r["multiplies_per_fragment"], path, line, "multiplies_per_fragment")
                g["rom_bits"] = number(r["rom_bits"], path, line, "rom_bits")
    except OSError as e:
        raise UserError("%s: %s" % (path, e.strerror))
    if not groups:
        raise UserError("%s: no rows" % path)
    points = []
    for (design, width), g in groups.items():
        n = len(g["error"])
        # Run time as the geometric mean over the scenes, so that each scene weighs the same
        # whatever its size (a dense mesh's frame takes many times a plane's).
        seconds = math.exp(sum(math.log(max(s, 1e-9)) for s in g["seconds"]) / n)
        points.append({"design": design, "width": width, "seconds": seconds,
                       "error": sum(g["error"]) / n, "worst_within": min(g["within"]), "area": g["area"],
                       "multiplies": g["multiplies"], "rom_bits": g["rom_bits"], "scenes": n})
    return points


def pareto_front(points, cost):
    """The points no other point beats on both `cost` and error (lower is better), by cost."""
    front = []
    for p in sorted(points, key=lambda p: (p[cost], p["error"])):
        if not front or p["error"] < front[-1]["error"]:
            front.append(p)
    return front


def label(p):
    return p["design"] + ("" if p["width"] == "float" else " " + p["width"])


def draw(points, error):
    positive = [p["error"] for p in points if p["error"] > 0]
    floor = min(positive) / 2 if positive else 1e-3
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.5))
    for ax, cost, xlabel in ((axes[0], "seconds", "host CPU seconds per frame, geometric mean over the scenes (bare loop, one thread)"),
                             (axes[1], "area", "area of VRU + IU (mul32 areas, docs/cost_model.md)")):
        designs = sorted({p["design"] for p in points})
        colours = plt.get_cmap("tab20")
        for i, d in enumerate(designs):
            mine = [p for p in points if p["design"] == d]
            ax.scatter([p[cost] for p in mine], [max(p["error"], floor) for p in mine], s=14,
                       color=colours(i % 20), label=d, zorder=3)
        front = pareto_front(points, cost)
        ax.plot([p[cost] for p in front], [max(p["error"], floor) for p in front], color="black",
                linewidth=1, zorder=2, label="Pareto front")
        for k, p in enumerate(front):
            ax.annotate(label(p), (p[cost], max(p["error"], floor)), textcoords="offset points",
                        xytext=(4, 6 if k % 2 == 0 else -11), fontsize=7)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("mean |error| against %s (8-bit levels)" % ("ideal" if error == "total" else "reference"))
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_title("Error against run time")
    axes[1].set_title("Error against hardware cost")
    axes[1].legend(fontsize=7, loc="best")
    n = max(p["scenes"] for p in points)
    fig.suptitle("bumpsim bench accuracy: every design x table width, mean over %d scene(s)" % n)
    fig.tight_layout()
    return fig


def print_table(points, cost):
    print("| design | tables | CPU s / frame (geo. mean) | area (mul32) | multipliers / fragment | ROM kbit | mean error "
          "(levels) | worst scene within 1 level |")
    print("|---|---|--:|--:|--:|--:|--:|--:|")
    for p in pareto_front(points, cost):
        tables = "float" if p["width"] == "float" else p["width"] + "-bit"
        print("| %s | %s | %.4f | %.2f | %.0f | %.0f | %.4f | %.2f %% |" % (
            p["design"], tables, p["seconds"], p["area"], p["multiplies"], p["rom_bits"] / 1024.0,
            p["error"], 100.0 * p["worst_within"]))


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("--out", required=True)
    ap.add_argument("--error", choices=["total", "shading"], default="total")
    ap.add_argument("--table", action="store_true", help="print the run-time Pareto front as Markdown")
    a = ap.parse_args(argv)
    try:
        points = read_points(a.csv, a.error)
        fig = draw(points, a.error)
        plot_sweep.save_atomically(fig, a.out)
    except UserError as e:
        print("plot_pareto.py: %s" % e, file=sys.stderr)
        return 2
    except OSError as e:
        print("plot_pareto.py: %s: cannot write: %s" % (a.out, e.strerror), file=sys.stderr)
        return 2
    if a.table:
        for cost, what in (("seconds", "run time"), ("area", "area")):
            print("\nPareto front, error against %s:\n" % what)
            print_table(points, cost)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
