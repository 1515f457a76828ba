#!/bin/bash
# Regenerates tests/golden/<scene>.png for every built-in scene with the built bumpsim, at the
# reduced size of golden.toml (what test_golden.cpp renders), and says which files changed.
#   tests/golden/update.sh [BUMPSIM]        (default: build/bumpsim of this tree)
# Review the changed images (e.g. bumpsim compare, or an image viewer) before committing them.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bumpsim=${1:-$here/../../build/bumpsim}
[ -x "$bumpsim" ] || { echo "update.sh: $bumpsim: not an executable (build first, or give its path)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

scenes=$("$bumpsim" compare --list-scenes)
for scene in $scenes; do
  "$bumpsim" run --scene "$scene" --config "$here/golden.toml" --out "$work/$scene" >"$work/$scene.log"
  target=$here/$scene.png
  if [ -f "$target" ] && cmp -s "$work/$scene/frame.png" "$target"; then
    echo "$scene: unchanged"
  else
    cp "$work/$scene/frame.png" "$target.tmp" && mv "$target.tmp" "$target"  # never half a file
    echo "$scene: written $target"
  fi
done
for f in "$here"/*.png; do
  [ -e "$f" ] || continue
  name=$(basename "$f" .png)
  grep -qx "$name" <<<"$scenes" || echo "$name: $f has no built-in scene (remove it?)" >&2
done
