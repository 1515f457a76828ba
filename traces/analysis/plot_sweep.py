#!/usr/bin/python3
"""Plot a bumpsim sweep's results.csv as a PNG (docs/sweeps.md).

    plot_sweep.py DIR/results.csv --x KEY --y FIELD [--y2 FIELD] [--group KEY] --out FILE.png
    plot_sweep.py DIR/results.csv --preset NAME --x KEY [--group KEY] --out FILE.png

One line per value of --group (or a single line), over the ok rows, sorted by x; --y2 on a
second axis at the right, dashed. A non-numeric x (an algorithm name) is drawn as categories.
Presets fill in y, y2, labels and scales for the three plots architects ask for:
  throughput   fragments per cycle against a latency or a lane count
  bandwidth    bytes per fragment against a cache size (x on a log2 scale)
  image-error  PSNR against a table width, host seconds on the second axis
Uses Debian's python3-matplotlib and python3-numpy (Agg backend, no display). The PNG is
written atomically (a temporary file beside it, then renamed). Exit status 2 for bad input.
"""
import argparse
import csv
import math
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PRESETS = {
    "throughput": {"y": "throughput.fragments_per_cycle", "title": "Throughput"},
    "bandwidth": {"y": "bandwidth.bytes_per_fragment", "title": "Bandwidth", "xlog": True},
    "image-error": {"y": "psnr_db", "y2": "host.seconds", "title": "Image error and run time"},
}

LABELS = {
    "frame.cycles": "cycles per frame",
    "throughput.fragments_per_cycle": "fragments per cycle",
    "bandwidth.bytes_per_fragment": "bytes per fragment",
    "bandwidth.gbytes_per_second": "bandwidth (GB/s)",
    "ops.table_accesses": "table accesses",
    "psnr_db": "PSNR against the reference (dB)",
    "max_error": "max error (8-bit levels)",
    "host.seconds": "host seconds per run",
}


class UserError(Exception):
    pass


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("csv", help="a sweep's results.csv")
    p.add_argument("--x", required=True, help="column on the x axis (a swept key)")
    p.add_argument("--y", help="column on the left y axis (a figure)")
    p.add_argument("--y2", help="column on the right y axis")
    p.add_argument("--group", help="one line per value of this column")
    p.add_argument("--preset", choices=sorted(PRESETS), help="y, y2, labels and scales")
    p.add_argument("--title", help="the plot's title")
    p.add_argument("--xlog", action="store_true", help="x on a log2 scale")
    p.add_argument("--out", required=True, help="the PNG to write")
    args = p.parse_args(argv)
    preset = PRESETS.get(args.preset, {})
    args.y = args.y or preset.get("y")
    args.y2 = args.y2 or preset.get("y2")
    args.title = args.title or preset.get("title")
    args.xlog = args.xlog or preset.get("xlog", False)
    if not args.y:
        p.error("give --y or a --preset")
    return args


def read_rows(path, needed):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            columns = reader.fieldnames or []
            rows = list(reader)
    except OSError as e:
        raise UserError(f"{path}: cannot read: {e.strerror}")
    for column in needed:
        if column not in columns:
            raise UserError(f"{path}: no column '{column}' (columns: {', '.join(columns)})")
    ok = [r for r in rows if r.get("status") == "ok"]
    if not ok:
        raise UserError(f"{path}: no ok rows to plot ({len(rows)} rows)")
    return ok


def number(text):
    try:
        value = float(text)
    except ValueError:
        return math.nan
    return value if math.isfinite(value) else math.nan


def size_text(value):
    """1024 -> 1k, 65536 -> 64k, 3 -> 3: tick labels of a log2 axis of sizes."""
    for factor, suffix in ((1 << 30, "G"), (1 << 20, "M"), (1 << 10, "k")):
        if value >= factor and value % factor == 0:
            return f"{int(value // factor)}{suffix}"
    return f"{value:g}"


def x_positions(rows, key):
    """Numbers when every x is one; else categories in order of first appearance."""
    texts = [r[key] for r in rows]
    values = [number(t) for t in texts]
    if all(not math.isnan(v) for v in values):
        return values, None
    categories = list(dict.fromkeys(texts))
    return [float(categories.index(t)) for t in texts], categories


def draw(args, rows):
    xs, categories = x_positions(rows, args.x)
    groups = list(dict.fromkeys(r[args.group] for r in rows)) if args.group else [None]
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
    ax2 = ax.twinx() if args.y2 else None
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    notes = []
    for n, group in enumerate(groups):
        members = [i for i, r in enumerate(rows) if group is None or r[args.group] == group]
        members.sort(key=lambda i: xs[i])
        x = np.array([xs[i] for i in members])
        several = len(set(x)) < len(x)  # other swept keys vary too: markers, no lines
        if several:
            notes.append("several rows per x" + (f" in {args.group}={group}" if group else "")
                         + ": drawn as markers (pass --group)")
        color = colors[n % len(colors)]
        # Without groups the second axis gets its own color; with groups the dashes tell it.
        color2 = colors[(n + 1) % len(colors)] if group is None else color
        label = f"{args.group}={group}" if group is not None else LABELS.get(args.y, args.y)
        for axis, column, style, c in ((ax, args.y, "-o", color), (ax2, args.y2, "--s", color2)):
            if axis is None:
                continue
            y = np.array([number(rows[i][column]) for i in members])
            if column == "psnr_db":
                identical = sum(1 for i in members if rows[i][column] == "")
                if identical:
                    notes.append(f"{identical} point(s) identical to the reference not drawn")
            keep = ~np.isnan(y)
            axis.plot(x[keep], y[keep], style.strip("-") if several else style, color=c,
                      markersize=4, label=label if axis is ax else LABELS.get(column, column))
    ax.set_xlabel(args.x)
    ax.set_ylabel(LABELS.get(args.y, args.y))
    if ax2 is not None:
        ax2.set_ylabel(LABELS.get(args.y2, args.y2) + (" (dashed)" if args.group else ""))
    if categories:
        ax.set_xticks(range(len(categories)), categories)
    elif args.xlog:  # log2, 0 allowed (no cache): ticks at the values swept
        values = sorted(set(xs))
        positive = [v for v in values if v > 0]
        ax.set_xscale("symlog", base=2, linthresh=positive[0] if positive else 1)
        ax.set_xticks(values, [size_text(v) for v in values])
        ax.minorticks_off()
    ax.grid(True, alpha=0.3)
    if args.group:
        ax.legend(fontsize="small", loc="best")
    elif ax2 is not None:
        handles = ax.get_legend_handles_labels()[0] + ax2.get_legend_handles_labels()[0]
        ax.legend(handles=handles, fontsize="small", loc="best")
    if args.title:
        ax.set_title(args.title)
    if notes:
        fig.text(0.01, 0.01, "; ".join(dict.fromkeys(notes)), fontsize="x-small", color="gray")
    fig.tight_layout()
    return fig


def save_atomically(fig, out):
    directory = os.path.dirname(os.path.abspath(out))
    fd, temp = tempfile.mkstemp(prefix=os.path.basename(out) + ".tmp.", dir=directory)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    try:
        os.chmod(temp, 0o666 & ~umask)  # as any new file, not mkstemp's 0600
        fig.savefig(temp, format="png")
        os.replace(temp, out)
    except BaseException:
        os.unlink(temp)
        raise


def main(argv):
    args = parse_args(argv)
    needed = [c for c in (args.x, args.y, args.y2, args.group) if c] + ["status"]
    try:
        rows = read_rows(args.csv, needed)
        fig = draw(args, rows)
        save_atomically(fig, args.out)
    except UserError as e:
        print(f"plot_sweep.py: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"plot_sweep.py: {args.out}: cannot write: {e.strerror}", file=sys.stderr)
        return 2
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
