#!/bin/bash
# bumpsim: install what the build needs (Debian 12), build, then run the main job or the tests.
#   ./setup.sh          install + build + run the main job (`bumpsim` on its built-in default)
#   ./setup.sh test     install + build + run the whole test suite (ctest)
# Idempotent and quiet when everything is already present and up to date.
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  build-essential cmake ninja-build pkg-config
  libsystemc-dev libglm-dev libopenimageio-dev catch2
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  python3-matplotlib python3-numpy
  libtinyobjloader-dev libtinygltf-dev libpng-dev xplanet-images
  slurm-wlm munge hyperfine  # the Slurm job-array test (tests/sweep); start-up timings (README)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq >/dev/null
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_dir="${BUMPSIM_BUILD_DIR:-build}"
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
# ninja's --quiet still says "no work to do" when up to date: filter that one line.
set +o pipefail
cmake --build "$build_dir" -- --quiet 2>&1 | { grep -v '^ninja: no work to do\.$' || true; }
build_status=${PIPESTATUS[0]}
set -o pipefail
[ "$build_status" -eq 0 ] || exit "$build_status"

case "${1:-run}" in
  run)  shift || true; exec "$build_dir/bumpsim" "$@" ;;
  test) cd "$build_dir" && exec ctest --output-on-failure -j "$(nproc)" ;;
  *)    echo "usage: $0 [run [bumpsim args...] | test]" >&2; exit 2 ;;
esac
