#!/bin/bash
# bumpsim: install what the build needs (Debian 12), build, then run the main job or the tests.
#   ./setup.sh          install + build + run the main job (`bumpsim` on its built-in default)
#   ./setup.sh test     install + build + run the whole test suite (ctest), then the fuzz replays and
#                       the hostile-input CLI tests under ASan + UBSan (build-sanitize/, those targets only)
#   ./setup.sh sanitize build with -fsanitize=address,undefined in build-sanitize/, run the suite
#   ./setup.sh fuzz [S] install clang, build the libFuzzer harnesses (build-fuzz/), run each S s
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
mode="${1:-run}"
# The fuzzers need clang and its libFuzzer runtime: installed by `./setup.sh fuzz` only.
[ "$mode" = fuzz ] && packages+=(clang-14 libclang-rt-14-dev)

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

# The fuzzers have their own clang build (tests/fuzz/run_fuzzers.sh).
if [ "$mode" = fuzz ]; then shift || true; exec tests/fuzz/run_fuzzers.sh "${1:-60}"; fi

build_dir="${BUMPSIM_BUILD_DIR:-build}"
cmake_args=(-DCMAKE_BUILD_TYPE=Release)
# ASan + UBSan (gcc), asserts kept, every UB report fatal. LeakSanitizer is off: it crashes
# scanning SystemC's coroutine stacks, and SystemC keeps its kernel objects until exit. The
# tests run several times slower there: every CTest timeout x 5 (BUMPSIM_TEST_TIMEOUT_SCALE).
sanitize_dir="${BUMPSIM_SANITIZE_DIR:-build-sanitize}"
sanitize_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1"
  -DBUMPSIM_TEST_TIMEOUT_SCALE=5
  "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
  "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined"
  "-DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=address,undefined")
sanitizer_environment() {
  export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
}
if [ "$mode" = sanitize ]; then
  build_dir="$sanitize_dir"
  cmake_args=("${sanitize_args[@]}")
  sanitizer_environment
fi

# build DIR [TARGET...]: configure DIR once, then build the targets (all when none), quietly.
build() {
  local dir=$1; shift
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S . -B "$dir" -G Ninja "${cmake_args[@]}" >/dev/null
  fi
  local targets=()
  (($#)) && targets=(--target "$@")
  # ninja's --quiet still says "no work to do" when up to date: filter that one line.
  set +o pipefail
  cmake --build "$dir" "${targets[@]}" -- --quiet 2>&1 | { grep -v '^ninja: no work to do\.$' || true; }
  local status=${PIPESTATUS[0]}
  set -o pipefail
  return "$status"
}
build "$build_dir"

case "$mode" in
  run)  shift || true; exec "$build_dir/bumpsim" "$@" ;;
  sanitize) cd "$build_dir" && exec ctest --output-on-failure -j "$(nproc)" ;;
  test)
    status=0
    (cd "$build_dir" && ctest --output-on-failure -j "$(nproc)") || status=$?
    # Then the fuzz corpora replays and the hostile-input CLI tests under ASan + UBSan, building
    # only what they run (tests/fuzz/README.md, "What the CI runs"); BUMPSIM_CI_SANITIZE=0 skips it.
    if [ "${BUMPSIM_CI_SANITIZE:-1}" != 0 ]; then
      cmake_args=("${sanitize_args[@]}")
      sanitizer_environment
      build "$sanitize_dir" bumpsim fuzzers
      (cd "$sanitize_dir" && ctest --output-on-failure -j "$(nproc)" -L 'fuzz|hostile') || status=$?
    fi
    exit "$status" ;;
  *)    echo "usage: $0 [run [bumpsim args...] | test | sanitize | fuzz [SECONDS]]" >&2; exit 2 ;;
esac
