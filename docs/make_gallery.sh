#!/bin/bash
# The gallery: every built-in scene rendered by the paper's pipeline and by the double-precision
# reference (`bumpsim compare --a paper --b reference`), 256 x 256 pixels per panel.
#   docs/make_gallery.sh [BUMPSIM]        (default: build/bumpsim of this tree)
# Writes docs/gallery/<scene>.png (the montage: paper | reference | difference, docs/compare.md)
# and prints a Markdown table for the README: scene, image, PSNR, max error and where, command.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bumpsim=${1:-$here/../build/bumpsim}
[ -x "$bumpsim" ] || { echo "make_gallery.sh: $bumpsim: not an executable (build first, or give its path)" >&2; exit 2; }
size=256
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$here/gallery"

echo "| scene | paper \| reference \| difference (0 to 32+ levels: black, blue, red, yellow) | PSNR | max error | command |"
echo "|---|---|--:|---|---|"
for scene in $("$bumpsim" compare --list-scenes); do
  options="--scene $scene --a paper --b reference --set frame.width=$size --set frame.height=$size"
  "$bumpsim" compare $options --out "$work/$scene" >"$work/$scene.log"
  cp "$work/$scene/montage.png" "$here/gallery/$scene.png.tmp"
  mv "$here/gallery/$scene.png.tmp" "$here/gallery/$scene.png"
  /usr/bin/python3 - "$work/$scene/compare.json" "$scene" "bumpsim compare $options --out out/" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
scene, command = sys.argv[2], sys.argv[3]
psnr = "identical" if c["psnr_db"] is None else "%.2f dB" % c["psnr_db"]
at = c["max_error_at"]
where = "%d levels at (%d, %d); %d of %d pixels differ" % (c["max_error"], at["x"], at["y"],
                                                           c["pixels_differing"], c["pixels"])
print("| %s | ![%s](docs/gallery/%s.png) | %s | %s | `%s` |" % (scene, scene, scene, psnr, where, command))
PY
done
