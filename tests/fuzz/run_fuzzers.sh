#!/bin/bash
# Builds the libFuzzer harnesses (tests/fuzz/README.md) if needed and runs each for SECONDS,
# then lists what they found. Usage: tests/fuzz/run_fuzzers.sh SECONDS [HARNESS...]
#   BUMPSIM_FUZZ_BUILD_DIR  build folder (default build-fuzz), clang-14, -DBUMPSIM_FUZZ=ON
#   BUMPSIM_FUZZ_JOBS       harnesses run at once (default 1)
# Per harness, in the build folder: corpus/NAME (what libFuzzer kept, reused by the next run),
# seeds/NAME (the repository's test files, refreshed each run), crashes/NAME (crash-*, timeout-*,
# oom-*, leak-* inputs), logs/NAME.log. Exit status 1 when any harness found something.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:?usage: $0 SECONDS [HARNESS...]}"
shift
build="${BUMPSIM_FUZZ_BUILD_DIR:-build-fuzz}"
jobs="${BUMPSIM_FUZZ_JOBS:-1}"
all=(fuzz_toml_text fuzz_config_file fuzz_scene_file fuzz_sweep_spec fuzz_obj fuzz_gltf
     fuzz_fragment_record fuzz_csv fuzz_cores)
if (($#)); then harnesses=("$@"); else harnesses=("${all[@]}"); fi

if [ ! -f "$build/build.ninja" ]; then
  launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++-14 \
    -DBUMPSIM_FUZZ=ON -DBUILD_TESTING=OFF "${launcher[@]}" >/dev/null
fi
nice -n 19 ninja -C "$build" -j2 fuzzers | { grep -v '^ninja: no work to do\.$' || true; }

# The seed corpus of each harness: the files tests/fuzz/CMakeLists.txt lists in fuzz/NAME.seeds
# (the repository's scenes, docs and test files) and the saved findings, tests/fuzz/regressions/.
rm -rf "$build/seeds"
for h in "${harnesses[@]}"; do
  mkdir -p "$build/seeds/$h"
  while IFS= read -r f; do
    [ -n "$f" ] && cp "$f" "$build/seeds/$h/$(basename "$f")"
  done < "$build/fuzz/$h.seeds"
  [ -d "tests/fuzz/regressions/$h" ] && cp tests/fuzz/regressions/"$h"/* "$build/seeds/$h/"
done

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# -timeout=120: a valid built-in scene (fig15: a 512 x 512 procedural world map on a 128 x 64
# sphere) takes about 10 s under ASan on a quiet machine, and libFuzzer's limit is wall-clock
# time: with other work on the machine the same input took 43 s, and 30 s reported it as a hang.
run_one() {
  local h="$1"
  mkdir -p "$build/corpus/$h" "$build/crashes/$h" "$build/logs"
  nice -n 19 "$build/fuzz/$h" "$build/corpus/$h" "$build/seeds/$h" \
    -max_total_time="$seconds" -timeout=120 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$build/crashes/$h/" > "$build/logs/$h.log" 2>&1 || true
}
running=0
for h in "${harnesses[@]}"; do
  run_one "$h" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
done
wait

found=0
printf '%-22s %8s %12s %8s  %s\n' harness seconds executions corpus findings
for h in "${harnesses[@]}"; do
  log="$build/logs/$h.log"
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  time=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | grep -o 'in [0-9]*' | grep -o '[0-9]*' || echo '?')
  corpus=$(find "$build/corpus/$h" -type f | wc -l)
  findings=$(find "$build/crashes/$h" -type f | wc -l)
  [ "$findings" -gt 0 ] && found=1
  printf '%-22s %8s %12s %8s  %s\n' "$h" "${time:-?}" "${execs:-?}" "$corpus" "$findings"
  find "$build/crashes/$h" -type f | sed 's/^/    /'
  grep -m1 -E '^SUMMARY|ERROR: (libFuzzer|AddressSanitizer)|runtime error' "$log" | sed 's/^/    /' || true
done
exit "$found"
