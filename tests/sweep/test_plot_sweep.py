#!/usr/bin/python3
"""traces/analysis/plot_sweep.py on a fixed results.csv: PNGs for each kind of plot, exit 2 for bad input.

    test_plot_sweep.py PLOT_SCRIPT WORK_DIR
Prints 'N passed, N failed' and exits non-zero on a failure.
"""
import contextlib
import importlib.util
import io
import os
import shutil
import struct
import sys

SCRIPT, WORK = sys.argv[1], sys.argv[2]
# Imported once and called as the command line would (one matplotlib start, not one per case).
spec = importlib.util.spec_from_file_location("plot_sweep", SCRIPT)
plot_sweep = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot_sweep)
RESULTS = """id,status,tables.bits,vru.algorithm,frame.cycles,throughput.fragments_per_cycle,\
bandwidth.bytes_per_fragment,bandwidth.gbytes_per_second,ops.table_accesses,psnr_db,max_error,\
error,host.seconds
a1,ok,8,paper,1000,0.5,4,1.2,900,31.5,12,,0.8
a2,ok,10,paper,1000,0.5,4,1.2,900,42.25,3,,0.9
a3,ok,12,paper,1000,0.5,4,1.2,900,,0,,1.1
b1,ok,8,cartesian,1500,0.33,6,1.8,0,35,6,,0.7
b2,error,10,cartesian,,,,,,,,"worker exit status 2: bad, value",
b3,ok,12,cartesian,1500,0.33,6,1.8,0,50,1,,0.75
"""
passed = failed = 0


def check(name, condition, detail=""):
    global passed, failed
    if condition:
        passed += 1
    else:
        failed += 1
        print(f"FAILED: {name} {detail}")


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return struct.unpack(">II", head[16:24])


class Outcome:
    def __init__(self, returncode, stderr):
        self.returncode, self.stderr = returncode, stderr


def plot(*args):
    err = io.StringIO()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
        try:
            code = plot_sweep.main([os.path.join(WORK, "results.csv"), *args])
        except SystemExit as e:  # argparse's exit for a bad command line
            code = e.code
    plot_sweep.plt.close("all")
    return Outcome(code, err.getvalue())


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
with open(os.path.join(WORK, "results.csv"), "w") as f:
    f.write(RESULTS)

for name, args in {
    "grouped": ["--x", "tables.bits", "--y", "frame.cycles", "--group", "vru.algorithm"],
    "preset-error": ["--preset", "image-error", "--x", "tables.bits", "--group", "vru.algorithm"],
    "preset-bandwidth": ["--preset", "bandwidth", "--x", "tables.bits"],
    "categories": ["--x", "vru.algorithm", "--y", "ops.table_accesses", "--y2", "max_error"],
}.items():
    out = os.path.join(WORK, name + ".png")
    r = plot(*args, "--out", out)
    check(name + " exit 0", r.returncode == 0, r.stderr)
    check(name + " is a 768x504 PNG", os.path.exists(out) and png_size(out) == (768, 504))
    check(name + " leaves no temporary file",
          not [f for f in os.listdir(WORK) if ".tmp." in f])

out = os.path.join(WORK, "bad.png")
r = plot("--x", "tables.bits", "--y", "frame.cycels", "--out", out)
check("unknown column: exit 2", r.returncode == 2)
check("unknown column: named", "no column 'frame.cycels'" in r.stderr, r.stderr)
check("unknown column: no file", not os.path.exists(out))
r = plot("--x", "tables.bits", "--out", out)
check("no y: exit 2", r.returncode == 2)
r = plot("--x", "tables.bits", "--y", "frame.cycles", "--out", os.path.join(WORK, "no/dir.png"))
check("unwritable output: exit 2", r.returncode == 2, r.stderr)
with open(os.path.join(WORK, "results.csv"), "w") as f:
    f.write(RESULTS.splitlines()[0] + "\n" + RESULTS.splitlines()[5] + "\n")
r = plot("--x", "tables.bits", "--y", "frame.cycles", "--out", out)
check("only error rows: exit 2", r.returncode == 2 and "no ok rows" in r.stderr, r.stderr)

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
