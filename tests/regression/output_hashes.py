#!/usr/bin/python3
"""Regression hashes of the model's outputs (docs/numeric_core.md, "Same answers").

    output_hashes.py BUMPSIM HASH_FILE [--write] [--jobs N] [--only SUBSTRING]

For every built-in scene x preset x numeric.index_bits x float / bit-accurate, at 128 x 128:
the SHA-256 of frame.png and of report.json without its `host` section; and for `bumpsim
eval`, `rotate` and `shade` on the fixed inputs beside this script: the SHA-256 of what they
write. Without --write, compares with HASH_FILE and exits 1 listing every line that differs
(a change must come with an updated hash file and its explanation in docs/numeric_core.md);
with --write, (re)writes HASH_FILE.
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import subprocess
import sys
import tempfile

SCENES = ["fig11a", "fig11b", "fig12a", "fig12b", "fig13", "fig14", "fig15"]
PRESETS = ["paper", "exact-angular", "cartesian", "kim", "reference", "blinn", "imem", "truga001", "visa",
           "texram", "angular-xyz"]
INDEX_BITS = [6, 8, 10, 12, 14]
MODES = {"float": "true", "bits": "false"}
HERE = os.path.dirname(os.path.abspath(__file__))


def sha256_file(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def sha256_text(text):
    return hashlib.sha256(text.encode()).hexdigest()


def run(cmd, cwd):
    r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd), r.returncode, r.stderr.strip()))
    return r.stdout


def frame_case(bumpsim, scene, preset, bits, mode):
    with tempfile.TemporaryDirectory() as tmp:
        run([bumpsim, "run", "--scene", scene, "--preset", preset,
             "--set", "numeric.index_bits=%d" % bits, "--set", "numeric.float_mode=" + MODES[mode],
             "--set", "frame.width=128", "--set", "frame.height=128", "--out", "o"], tmp)
        with open(os.path.join(tmp, "o", "report.json")) as f:
            report = json.load(f)
        report.pop("host", None)  # and the legend of its fields: how fast, not what
        for k in [k for k in report.get("legend", {}) if k.startswith("host.")]:
            del report["legend"][k]
        stripped = json.dumps(report, sort_keys=True, separators=(",", ":"))
        key = "run %s %s %d %s" % (scene, preset, bits, mode)
        return [(key + " frame.png", sha256_file(os.path.join(tmp, "o", "frame.png"))),
                (key + " report.json", sha256_text(stripped))]


def unit_cases(bumpsim):
    out = []
    with tempfile.TemporaryDirectory() as tmp:
        out.append(("eval --samples 3000 --seed 7",
                    sha256_text(run([bumpsim, "eval", "--samples", "3000", "--seed", "7"], tmp))))
        for alg in ["paper", "exact-angular", "cartesian", "reference", "blinn", "texram"]:
            for tables in ["float", "6", "8", "10", "12", "14"]:
                run([bumpsim, "rotate", "--algorithm", alg, "--tables", tables,
                     "--input", os.path.join(HERE, "rotate_inputs.csv"), "--output", "r.csv"], tmp)
                out.append(("rotate %s %s" % (alg, tables), sha256_file(os.path.join(tmp, "r.csv"))))
        for alg in ["paper", "kim", "cartesian", "reference", "truga001", "imem", "visa"]:
            for tables in ["float", "6", "8", "10", "12", "14"]:
                run([bumpsim, "shade", "--algorithm", alg, "--tables", tables,
                     "--input", os.path.join(HERE, "shade_inputs.csv"), "--output", "s.csv"], tmp)
                out.append(("shade %s %s" % (alg, tables), sha256_file(os.path.join(tmp, "s.csv"))))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bumpsim")
    ap.add_argument("hash_file")
    ap.add_argument("--write", action="store_true")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--only", default="")
    a = ap.parse_args()
    bumpsim = os.path.abspath(a.bumpsim)

    cases = [(s, p, b, m) for s in SCENES for p in PRESETS for b in INDEX_BITS for m in MODES]
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = [pool.submit(frame_case, bumpsim, *c) for c in cases
                   if a.only in "run %s %s %d %s" % c]
        if a.only in "eval rotate shade":
            futures.append(pool.submit(unit_cases, bumpsim))
        for f in futures:
            results.update(f.result())

    lines = ["%s  %s" % (h, k) for k, h in sorted(results.items())]
    if a.write:
        with open(a.hash_file, "w") as f:
            f.write("\n".join(lines) + "\n")
        print("wrote %d hashes to %s" % (len(lines), a.hash_file))
        return 0
    expected = {}
    with open(a.hash_file) as f:
        for line in f:
            h, k = line.rstrip("\n").split("  ", 1)
            expected[k] = h
    differ = [k for k in sorted(results) if expected.get(k) != results[k]]
    for k in differ:
        print("DIFFERS: %s (expected %s, got %s)" % (k, expected.get(k, "none"), results[k]))
    print("%d of %d hashes equal" % (len(results) - len(differ), len(results)))
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
