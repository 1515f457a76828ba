#!/usr/bin/python3
"""Plot the what-if of `bumpsim bench timing --json FILE` (docs/pipeline.md, README "Timing"):
frame cycles against the bump memory's latency, one line per outstanding limit, LT solid and
the cycle-stepped reference as markers.

    plot_timing_whatif.py BENCH.json --out FILE.png

Uses Debian's python3-matplotlib (Agg backend). The PNG is written atomically (a temporary file
beside it, then renamed). Exit status 2 for bad input.
"""
import argparse
import json
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench_json")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    try:
        with open(a.bench_json) as f:
            bench = json.load(f)
        rows = bench["what_if"]
        size = bench["frame_size"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        print("plot_timing_whatif.py: %s: not a `bumpsim bench timing --json` file (%s)" % (a.bench_json, e),
              file=sys.stderr)
        return 2
    limits = sorted({r["max_outstanding"] for r in rows}, key=lambda k: (k == 0, k))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k in limits:
        pts = sorted((r["latency"], r["lt_cycles"], r["reference_cycles"]) for r in rows if r["max_outstanding"] == k)
        label = "unbounded" if k == 0 else "K = %d" % k
        line, = ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", label=label + " (LT)")
        ax.plot([p[0] for p in pts], [p[2] for p in pts], "o", color=line.get_color(), fillstyle="none",
                label=label + " (reference)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("memory.bvf.latency (cycles)")
    ax.set_ylabel("frame.cycles")
    ax.set_title("plane %d x %d: frame cycles against the bump memory's latency,\n"
                 "K = memory.bvf.max_outstanding" % (size, size))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    out_dir = os.path.dirname(os.path.abspath(a.out))
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=out_dir)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=100)
        os.chmod(tmp, 0o644)
        os.replace(tmp, a.out)
    except BaseException:
        os.unlink(tmp)
        raise
    return 0


if __name__ == "__main__":
    sys.exit(main())
