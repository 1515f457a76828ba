#!/bin/bash
# End-to-end tests of the bumpsim executable's unit-level subcommands.
#   cli_tests.sh BUMPSIM WORKDIR TEST
# Each TEST runs in a fresh WORKDIR; a failed check prints what was expected and exits 1.
set -uo pipefail
bumpsim=$1 work=$2 test=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

fail() { echo "FAIL ($test): $*" >&2; exit 1; }
# awk with pi and degree helpers
calc() { awk -v pi="$(awk 'BEGIN{printf "%.17g", atan2(0,-1)}')" "BEGIN{ $1 }"; }
near() {  # near VALUE EXPECTED TOLERANCE WHAT
  calc "d = $1 - $2; if (d < 0) d = -d; exit !(d <= $3)" || fail "$4: got $1, expected $2 +- $3"
}
field() {  # field FILE ROW COLUMN_NAME: the value in data row ROW (1-based)
  awk -F, -v row="$2" -v name="$3" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i }
    NR == row + 1 { if (!c) exit 1; print $c }' "$1" || fail "$1 has no column $3"
}
deg() { calc "printf \"%.12f\", $1 * 180 / pi"; }
rad() { calc "printf \"%.17g\", $1 * pi / 180"; }
no_output_left() {  # no_output_left NAME: neither NAME nor a temporary NAME.tmp.* exists
  compgen -G "$1*" >/dev/null && fail "output left behind: $(ls "$1"*)"
  return 0
}
expect_user_error() {  # expect_user_error OUTPUT_NAME PATTERN... -- ARGS...
  local out=$1; shift; local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done; shift
  "$bumpsim" "$@" >stdout.txt 2>stderr.txt; local rc=$?
  [ $rc -eq 2 ] || fail "exit status $rc, expected 2 for: $* (stderr: $(cat stderr.txt))"
  for p in "${patterns[@]}"; do
    grep -qF -- "$p" stderr.txt || fail "message lacks '$p': $(cat stderr.txt)"
  done
  no_output_left "$out"
}

# A = (45, 45) deg, N = (0, 0); A = (60, 50), N = (10, 30) (docs/errata.md, E3 and E4); one extra
# column that must be ignored.
worked_csv() {
  { echo "id,phi_a,theta_a,phi_n,theta_n"
    echo "first,$(rad 45),$(rad 45),0,0"
    echo "second,$(rad 60),$(rad 50),$(rad 10),$(rad 30)"; } > "$1"
}

case "$test" in
rotate_worked_cases)
  worked_csv in.csv
  for alg in paper exact-angular cartesian reference; do
    "$bumpsim" rotate --algorithm $alg --tables float --input in.csv --output $alg.csv \
      > $alg.txt || fail "rotate $alg failed"
    [ "$(head -1 $alg.csv)" = "phi_a,theta_a,phi_n,theta_n,phi_r,theta_r" ] ||
      fail "$alg header: $(head -1 $alg.csv)"
    [ "$(wc -l < $alg.csv)" -eq 3 ] || fail "$alg: $(wc -l < $alg.csv) lines, expected 3"
    [ "$(field $alg.csv 2 phi_n)" = "$(rad 10)" ] || fail "$alg: phi_n not repeated exactly"
  done
  near "$(deg "$(field paper.csv 1 phi_r)")" 45 0.005 "paper phi"
  near "$(deg "$(field paper.csv 1 theta_r)")" 53.51 0.005 "paper theta (E3)"
  near "$(deg "$(field paper.csv 2 phi_r)")" 90.85 0.005 "paper phi (E4)"
  # docs/errata.md (E4) rounds this one to 36.24; the model's value is 36.2347 (|Z| resolution of E5)
  near "$(deg "$(field paper.csv 2 theta_r)")" 36.2347 0.0005 "paper theta (E4)"
  for alg in exact-angular cartesian; do
    near "$(deg "$(field $alg.csv 1 theta_r)")" 45 1e-9 "$alg theta"
    near "$(field $alg.csv 2 phi_r)" "$(field reference.csv 2 phi_r)" 1e-12 "$alg phi vs reference"
    near "$(field $alg.csv 2 theta_r)" "$(field reference.csv 2 theta_r)" 1e-12 "$alg theta vs reference"
  done
  near "$(deg "$(field reference.csv 2 phi_r)")" 79.85 0.005 "reference phi"
  # acos(cos 50 cos 30 + sin 50 sin 30 cos 50) = 36.5947 deg (docs/errata.md, E4, rounds it to 36.60)
  near "$(deg "$(field reference.csv 2 theta_r)")" 36.5947 0.0005 "reference theta"
  grep -q "multiplies 3, adds 8, divides 0, square roots 0; table accesses 9" paper.txt ||
    fail "paper op counts (section 5.1): $(cat paper.txt)"
  grep -q "numeric configuration: float" paper.txt || fail "configuration not reported"
  ;;
rotate_bit_accurate)
  worked_csv in.csv
  "$bumpsim" rotate --algorithm exact-angular --tables 12 --entry-bits 20 --input in.csv \
    --output out.csv > out.txt || fail "rotate failed"
  "$bumpsim" rotate --algorithm reference --tables float --input in.csv --output ref.csv >/dev/null
  grep -q "12-bit tables, 20-bit entries, 32-bit datapath" out.txt || fail "$(cat out.txt)"
  t=$(field out.csv 2 theta_r) r=$(field ref.csv 2 theta_r)
  near "$(deg "$t")" "$(deg "$r")" 0.2 "exact-angular 12-bit theta"
  calc "d = $t - $r; exit !(d > 1e-9 || d < -1e-9)" || fail "12-bit tables gave the exact result: not quantised?"
  ;;
rotate_tangent)
  # A tangent equal to e_theta(N) is the default frame: same result; e_phi(N) turns it by 90 deg.
  n_phi=$(rad 10) n_theta=$(rad 30)
  { echo "phi_a,theta_a,phi_n,theta_n,phi_t,theta_t"
    echo "$(rad 60),$(rad 50),$n_phi,$n_theta,$n_phi,$(rad 120)"
    echo "$(rad 60),$(rad 50),$n_phi,$n_theta,$(rad 100),$(rad 90)"; } > in.csv
  worked_csv plain.csv
  "$bumpsim" rotate --algorithm cartesian --tables float --input in.csv --output t.csv >/dev/null ||
    fail "rotate with tangent failed"
  "$bumpsim" rotate --algorithm cartesian --tables float --input plain.csv --output p.csv >/dev/null
  head -1 t.csv | grep -q "phi_t,theta_t,phi_r,theta_r" || fail "tangent columns not repeated"
  near "$(field t.csv 1 theta_r)" "$(field p.csv 2 theta_r)" 1e-12 "theta with tangent e_theta"
  near "$(field t.csv 1 phi_r)" "$(field p.csv 2 phi_r)" 1e-12 "phi with tangent e_theta"
  near "$(field t.csv 2 theta_r)" "$(field p.csv 2 theta_r)" 1e-12 "theta with tangent e_phi"
  near "$(deg "$(field t.csv 2 phi_r)")" "$(calc "printf \"%.12f\", $(deg "$(field p.csv 2 phi_r)") - 90 + 360")" 1e-9 \
    "phi with tangent e_phi: turned by -90 deg"
  ;;
rotate_missing_column)
  printf 'phi_a,theta_a,phi_n\n1,1,1\n' > missing.csv
  expect_user_error out.csv "missing.csv:1" "theta_n" -- \
    rotate --algorithm paper --tables float --input missing.csv --output out.csv
  ;;
rotate_not_a_number)
  printf 'phi_a,theta_a,phi_n,theta_n\n1,1,1,1\n1,abc,1,1\n' > bad.csv
  expect_user_error out.csv "bad.csv:3:theta_a (column 2)" "not a number" -- \
    rotate --algorithm paper --tables 10 --input bad.csv --output out.csv
  printf 'phi_a,theta_a,phi_n,theta_n\n1,1,1,1\n1,1,inf,1\n' > inf.csv
  expect_user_error out.csv "inf.csv:3:phi_n (column 3)" "not finite" -- \
    rotate --algorithm paper --tables 10 --input inf.csv --output out.csv
  printf 'phi_a,theta_a,phi_n,theta_n\n1,1,1,1\n1,1,1\n' > short.csv
  expect_user_error out.csv "short.csv:3" "3 fields" -- \
    rotate --algorithm paper --tables 10 --input short.csv --output out.csv
  ;;
rotate_out_of_range)
  printf 'phi_a,theta_a,phi_n,theta_n\n1,1,1,1\n1,3.2,1,1\n' > theta.csv
  expect_user_error out.csv "theta.csv:3:theta_a (column 2)" "out of range" -- \
    rotate --algorithm exact-angular --tables float --input theta.csv --output out.csv
  printf 'phi_a,theta_a,phi_n,theta_n\n1,1,1,1\n1,1,-7,1\n' > phi.csv
  expect_user_error out.csv "phi.csv:3:phi_n (column 3)" "out of range" -- \
    rotate --algorithm exact-angular --tables float --input phi.csv --output out.csv
  # inside the tolerance and the wrap range: accepted, theta clamped, phi wrapped
  printf 'phi_a,theta_a,phi_n,theta_n\n12.5,3.1415926545,0,0\n-6.28,-1e-10,0,0\n' > edge.csv
  "$bumpsim" rotate --algorithm reference --tables float --input edge.csv --output edge_out.csv \
    >/dev/null || fail "edge values rejected"
  near "$(field edge_out.csv 1 theta_r)" "$(calc 'printf "%.17g", pi')" 1e-12 "theta clamped to pi"
  near "$(field edge_out.csv 2 theta_r)" 0 1e-12 "theta clamped to 0"
  ;;
rotate_bad_options)
  worked_csv in.csv
  expect_user_error out.csv "--algorithm" -- \
    rotate --algorithm nonsense --tables float --input in.csv --output out.csv
  expect_user_error out.csv "--tables" -- \
    rotate --algorithm paper --tables 17 --input in.csv --output out.csv
  expect_user_error out.csv "--tables" -- \
    rotate --algorithm paper --tables flaot --input in.csv --output out.csv
  expect_user_error out.csv "--entry-bits" -- \
    rotate --algorithm paper --tables 10 --entry-bits 33 --input in.csv --output out.csv
  expect_user_error out.csv "nowhere.csv" -- \
    rotate --algorithm paper --tables 10 --input nowhere.csv --output out.csv
  ;;
rotate_keeps_old_output)
  # A failure half-way leaves an existing output file untouched (written atomically).
  echo "previous contents" > out.csv
  printf 'phi_a,theta_a,phi_n,theta_n\n1,1,1,1\n1,1,1,1\n1,x,1,1\n' > bad.csv
  "$bumpsim" rotate --algorithm paper --tables 10 --input bad.csv --output out.csv 2>/dev/null
  [ $? -eq 2 ] || fail "expected exit status 2"
  [ "$(cat out.csv)" = "previous contents" ] || fail "existing output was changed"
  [ "$(ls | grep -c 'out.csv')" -eq 1 ] || fail "temporary file left behind: $(ls)"
  ;;
shade_small_csv)
  { echo "phi_l,theta_l,phi_h,theta_h,phi_np,theta_np"
    echo "0,0,0,0,0,0"
    echo "0,$(rad 60),0,$(rad 30),0,0"
    echo "1,2.5,2,1.2,0.3,0.4"; } > in.csv
  for alg in paper kim cartesian reference; do
    "$bumpsim" shade --algorithm $alg --tables 10 --input in.csv --output $alg.csv > $alg.txt ||
      fail "shade $alg failed"
    [ "$(head -1 $alg.csv)" = \
      "phi_l,theta_l,phi_h,theta_h,phi_np,theta_np,n_dot_l,n_dot_h,diffuse,specular,intensity,level" ] ||
      fail "$alg header: $(head -1 $alg.csv)"
    [ "$(wc -l < $alg.csv)" -eq 4 ] || fail "$alg: wrong number of rows"
    near "$(field $alg.csv 1 n_dot_l)" 1 1e-3 "$alg N'.L' for L = N'"
    [ "$(field $alg.csv 1 level)" = 255 ] || fail "$alg level for L = H = N'"
    near "$(field $alg.csv 2 n_dot_l)" 0.5 2e-3 "$alg N'.L' at 60 deg"
    # level = round(255 clamp(intensity, 0, 1)) on every row
    awk -F, 'NR > 1 { v = $11; if (v > 1) v = 1; if (v < 0) v = 0;
                      if ($12 != int(255 * v + 0.5)) { print "row " NR - 1 ": " $0; bad = 1 } }
             END { exit bad }' $alg.csv || fail "$alg level != round(255 clamp(intensity))"
  done
  near "$(field reference.csv 2 intensity)" "$(calc 'printf "%.17g", 0.1 + 0.6 * 0.5 + 0.3 * (sqrt(3) / 2)^16')" 1e-12 \
    "reference Phong (default parameters)"
  grep -q "multiplies 2, adds 13, divides 0, square roots 0; table accesses 8 (cos 6, diffuse 1, specular 1)" paper.txt ||
    fail "paper illumination counts (section 5.2): $(cat paper.txt)"
  # E8 as printed flips the sign of the sin-sin term: at L = (0, 60 deg), N' = (0, 30 deg) the
  # corrected N'.L' is cos 30 deg, the printed one cos 90 deg = 0.
  { echo "phi_l,theta_l,phi_np,theta_np"; echo "0,$(rad 60),0,$(rad 30)"; } > e8.csv
  "$bumpsim" shade --algorithm paper --tables float --no-specular --input e8.csv --output fixed.csv >/dev/null ||
    fail "--no-specular without phi_h/theta_h failed"
  "$bumpsim" shade --algorithm paper --tables float --no-specular --printed-e8-sign \
    --input e8.csv --output printed.csv > printed.txt || fail "--printed-e8-sign failed"
  near "$(field fixed.csv 1 n_dot_l)" "$(calc 'printf "%.17g", sqrt(3) / 2')" 1e-12 "E8 corrected"
  near "$(field printed.csv 1 n_dot_l)" 0 1e-12 "E8 as printed"
  near "$(field fixed.csv 1 specular)" 0 0 "no specular path"
  ;;
shade_bad_input)
  { echo "phi_l,theta_l,phi_h,theta_h,phi_np"; echo "0,0,0,0,0"; } > missing.csv
  expect_user_error out.csv "missing.csv:1" "theta_np" -- \
    shade --algorithm kim --tables 8 --input missing.csv --output out.csv
  { echo "phi_l,theta_l,phi_h,theta_h,phi_np,theta_np"; echo "0,0,0,0,0,0"; echo "0,0,0,4,0,0"; } > range.csv
  expect_user_error out.csv "range.csv:3:theta_h (column 4)" "out of range" -- \
    shade --algorithm kim --tables 8 --input range.csv --output out.csv
  expect_user_error out.csv "--shininess" -- \
    shade --algorithm paper --tables 8 --shininess 0.5 --input range.csv --output out.csv
  expect_user_error out.csv "--ka" -- \
    shade --algorithm paper --tables 8 --ka -1 --input range.csv --output out.csv
  expect_user_error out.csv "--light-intensity" -- \
    shade --algorithm paper --tables 8 --light-intensity nan --input range.csv --output out.csv
  expect_user_error out.csv "--algorithm" -- \
    shade --algorithm exact-angular --tables 8 --input range.csv --output out.csv
  ;;
tables_hex)
  "$bumpsim" tables --index-bits 6 --entry-bits 12 --light-index-bits 5 --out hex/sub > out.txt ||
    fail "tables failed"
  files=$(ls hex/sub/*.hex | wc -l)
  [ "$files" -ge 9 ] || fail "only $files .hex files"
  [ "$(grep -c '\.hex$' out.txt)" -eq "$files" ] || fail "summary lines != files: $(cat out.txt)"
  for t in sin cos asin atan rsin rcos tprop diffuse specular; do
    [ -f hex/sub/$t.hex ] || fail "no $t.hex"
  done
  for f in hex/sub/*.hex; do
    name=$(basename "$f" .hex)
    case $name in diffuse|specular) n=32 bits=5 ;; *) n=64 bits=6 ;; esac
    # one pass per file: every line a header comment or a 3-digit hex word; n words; the
    # header names table, function, domain, index format, entry format, count, generator
    awk -v n=$n -v bits=$bits -v name="$name" -v f="$f" '
      /^\/\// { if (words) { print f ": comment after the data"; bad = 1 }
                 if ($0 ~ "^// table: *" name "$") h["table"] = 1
                 if ($0 ~ /^\/\/ function: ./) h["function"] = 1
                 if ($0 ~ /^\/\/ domain: ./) h["domain"] = 1
                 if ($0 ~ "^// index: *" bits "-bit address") h["index"] = 1
                 if ($0 ~ /^\/\/ entry: *[su]12\.-?[0-9]+: .*1 LSB = 2\^/) h["entry"] = 1
                 if ($0 ~ "^// entries: *" n " ") h["entries"] = 1
                 if ($0 ~ /^\/\/ generator: bumpsim /) h["generator"] = 1
                 next }
      /^[0-9a-f][0-9a-f][0-9a-f]$/ { ++words; next }
      { print f ":" NR ": not a 3-digit hex word: " $0; bad = 1 }
      END { if (words != n) { print f ": " words " words, expected " n; bad = 1 }
            split("table function domain index entry entries generator", k, " ")
            for (i in k) if (!(k[i] in h)) { print f ": header lacks " k[i]; bad = 1 }
            exit bad }' "$f" || fail "$f is not a well-formed table"
  done
  # s12.10: 1.0 = 0x400, -1.0 = 0xc00 (two's complement in 12 bits); address 16 = a quarter turn
  grep -q '^// entry: *s12\.10:' hex/sub/sin.hex || fail "sin entry format is not s12.10"
  word() { grep -v '^//' "$1" | sed -n "$(($2 + 1))p"; }
  [ "$(word hex/sub/sin.hex 0)" = 000 ] || fail "sin(0)"
  [ "$(word hex/sub/sin.hex 16)" = 400 ] || fail "sin(90 deg) = $(word hex/sub/sin.hex 16)"
  [ "$(word hex/sub/sin.hex 48)" = c00 ] || fail "sin(270 deg) = $(word hex/sub/sin.hex 48)"
  [ "$(word hex/sub/cos.hex 0)" = 400 ] || fail "cos(0)"
  compgen -G "hex/sub/*.tmp.*" >/dev/null && fail "temporary files left"
  expect_user_error hex2 "--index-bits" -- tables --index-bits 3 --out hex2
  ;;
stress_command)
  "$bumpsim" stress --vectors 3000 --min-bits 8 --max-bits 10 --threads 1 --json s1.json > one.txt ||
    fail "stress failed: $(head -5 one.txt)"
  "$bumpsim" stress --vectors 3000 --min-bits 8 --max-bits 10 --threads 2 --json s2.json > two.txt ||
    fail "stress failed"
  # Only the host line (time, threads) may differ between thread counts.
  diff <(grep -v ' M vectors/s' one.txt | grep -v '^JSON:') <(grep -v ' M vectors/s' two.txt | grep -v '^JSON:') ||
    fail "stress depends on the thread count"
  grep -q '^Outputs not finite: 0; out of range: 0' one.txt || fail "failures: $(sed -n 3,6p one.txt)"
  for t in "Rotation, paper" "Rotation, exact-angular" "Illumination, paper" "Illumination, kim"; do
    grep -q "^## $t: max error" one.txt || fail "no table '$t'"
  done
  grep -q '^| denormal | ' one.txt && grep -q '^| yk-near-1 | ' one.txt || fail "family rows missing"
  grep -q '| float | 8-bit | 9-bit | 10-bit |$' one.txt || fail "columns: $(grep -m1 '^| family' one.txt)"
  grep -Eiq '(^|[^a-z])(nan|inf)([^a-z]|$)' one.txt s1.json && fail "NaN or Inf printed"
  grep -q '"first_failure"' s1.json && fail "a failure recorded: $(grep -m1 first_failure s1.json)"
  grep -q '"p99_99_error"' s1.json || fail "JSON lacks cells"
  expect_user_error none "--min-bits" "--max-bits" -- stress --min-bits 10 --max-bits 8
  expect_user_error none "--vectors" -- stress --vectors 0
  expect_user_error none "--max-bits" -- stress --max-bits 17
  expect_user_error none "--seed" -- stress --seed -1
  mkdir folder
  expect_user_error none "folder" -- stress --vectors 10 --json folder
  ;;
eval_small)
  "$bumpsim" eval --samples 2000 --seed 7 --json e.json > out.txt || fail "eval failed"
  mv e.json first.json
  "$bumpsim" eval --samples 2000 --seed 7 --json e.json > again.txt || fail "eval failed"
  cmp -s out.txt again.txt && cmp -s first.json e.json || fail "eval is not deterministic"
  for seed in -1 18446744073709551616 1e3 0x10 ""; do  # neither wrapped nor clamped: refused
    expect_user_error none "--seed" -- eval --samples 10 --seed "$seed"
  done
  # through a file: grep -q leaving a pipe early would stop eval with SIGPIPE (a failure under pipefail)
  "$bumpsim" eval --samples 10 --seed 18446744073709551615 > largest.txt || fail "eval failed"
  grep -q -- "--seed 18446744073709551615" largest.txt || fail "the largest seed is not taken as given"
  grep -Eiq '(^|[^a-z])(nan|inf)([^a-z]|$)' out.txt e.json && fail "NaN or Inf printed: $(grep -Ei 'nan|inf' out.txt e.json)"
  for h in "Vector rotation, lit case" "Vector rotation, whole sphere" "Illumination"; do
    grep -q "^### $h" out.txt || fail "no block '$h'"
  done
  [ "$(grep -c '^| paper |' out.txt)" -eq 10 ] || fail "paper rows: $(grep -c '^| paper |' out.txt)"
  [ "$(grep -Ec '^\| (exact-angular|cartesian|kim) \|' out.txt)" -eq 18 ] || fail "row count"
  row() { grep "^| $1 | $2 |" out.txt | head -1 | awk -F'|' -v c="$3" '{ gsub(/ /, "", $(c + 3)); print $(c + 3) }'; }
  # column 1 = mean, 2 = p99, 3 = max (rotation, lit block comes first)
  calc "exit !($(row paper float 1) > 5 && $(row paper float 1) < 40)" || fail "paper float mean $(row paper float 1)"
  calc "exit !($(row exact-angular float 3) < 1e-9)" || fail "exact-angular float max $(row exact-angular float 3)"
  calc "exit !($(row exact-angular 8-bit 1) > $(row exact-angular 12-bit 1))" ||
    fail "exact-angular: 8-bit tables not worse than 12-bit"
  calc "exit !($(row cartesian 10-bit 3) < 0.1)" || fail "cartesian 10-bit max"
  grep -q '"blocks"' e.json && grep -q '"rotation_lit"' e.json && grep -q '"illumination"' e.json ||
    fail "JSON lacks blocks"
  # rotation lit 5 algorithms x 4, whole sphere 2 x 2, illumination 7 x 4
  [ "$(grep -c '"p99"' e.json)" -eq 52 ] || fail "JSON rows: $(grep -c '"p99"' e.json)"
  calc "exit !($(row truga001 float 3) > 0)" || fail "truga001 float: no error from its reflection angle"
  calc "exit !($(row imem float 3) == 0)" || fail "imem float max $(row imem float 3)"
  grep -q "bumpsim eval --samples 2000 --seed 7" out.txt || fail "command not stated"
  ;;
run_scene_file)  # docs/scenes.md: a scene file's camera gives the frame size
  cat > scene.toml <<'SCENE'
[camera]
position = [0.0, 1.0, 4.0]
width = 40
height = 30
[[light]]
type = "directional"
direction = [0.2, 0.6, 0.8]
[[light]]
type = "point"
position = [1.0, 2.0, 2.0]
[[material]]
name = "bumpy"
bump_map = { procedural = "grid", size = 32, cells = 4 }
[[object]]
type = "sphere"
material = "bumpy"
segments = 16
rings = 8
SCENE
  "$bumpsim" run --scene scene.toml --out out > out.txt 2>err.txt || fail "run failed: $(cat err.txt)"
  [ -f out/report.json ] && [ -f out/frame.png ] || fail "no report.json or frame.png"
  size=$(od -An -tu1 -j16 -N8 out/frame.png | awk '{ print $3 * 256 + $4 "x" $7 * 256 + $8 }')
  [ "$size" = 40x30 ] || fail "frame is $size, expected the scene's 40x30"
  grep -q "scene scene.toml, 40 x 30" out.txt || fail "summary: $(head -1 out.txt)"
  "$bumpsim" run --scene scene.toml --set frame.width=24 --out out2 > /dev/null 2>&1 || fail "run --set failed"
  size=$(od -An -tu1 -j16 -N8 out2/frame.png | awk '{ print $3 * 256 + $4 "x" $7 * 256 + $8 }')
  [ "$size" = 24x30 ] || fail "frame is $size, expected frame.width=24 with the scene's height 30"
  ;;
run_bad_scene_file)
  printf '[[light]]\ntype = "directional"\ndirection = [0, 0, 1]\n[[object]]\ntype = "plane"\nuv_repat = 2\n' > bad.toml
  expect_user_error out "bad.toml:6:1: object[1].uv_repat: unknown key" -- run --scene bad.toml --out out
  printf '[[light]]\ntype = "directional"\ndirection = [0, 0, 1]\n[[material]]\nname = "m"\nbump_map = "gone.png"\n[[object]]\ntype = "plane"\nmaterial = "m"\n' > missing.toml
  expect_user_error out "missing.toml:6: material 'm' bump_map" "gone.png" -- run --scene missing.toml --out out
  expect_user_error out "--scene nowhere.toml: neither a built-in scene" "fig11a" -- run --scene nowhere.toml --out out
  ;;
replay_traces)
  # A replay of an unchanged configuration gives the run's traces byte for byte (the same
  # batches and memory requests at the same cycles); a changed one gives other cycles.
  small="--scene fig14 --set frame.width=48 --set frame.height=48"
  mkdir run replay
  "$bumpsim" run $small --out run --record-fragments run/frame.frag --perfetto run/trace.json --stl run/stl \
    >/dev/null || fail "run failed"
  "$bumpsim" replay run/frame.frag --out replay --perfetto replay/trace.json --stl replay/stl >/dev/null ||
    fail "replay failed"
  cmp -s run/trace.json replay/trace.json || fail "replay's Perfetto trace differs from the run's"
  for m in bvf texture framebuffer depth; do
    cmp -s "run/stl/$m.stl" "replay/stl/$m.stl" || fail "replay's $m.stl differs from the run's"
  done
  [ "$(grep -c ': (' run/stl/bvf.stl)" -gt 10 ] || fail "bvf.stl has almost no requests"
  "$bumpsim" replay run/frame.frag --set memory.bvf.latency=200 --out slow --stl slow/stl >/dev/null ||
    fail "replay with a slower memory failed"
  cmp -s run/stl/bvf.stl slow/stl/bvf.stl && fail "a 200-cycle BVF memory left the BVF trace's cycles unchanged"
  ;;
threads_same_outputs)
  # host.threads changes only how fast: 1, 2 and 7 threads give the same image, the same report
  # less its host section, and the same traces byte for byte (model/render/block_shading.h).
  for scene in fig11a fig11b fig12a fig12b fig13 fig14 fig15; do
    for t in 1 2 7; do
      d=$scene.t$t; mkdir $d
      "$bumpsim" run --scene $scene --set frame.width=96 --set frame.height=80 --set host.threads=$t --out $d \
        --vcd $d/trace.vcd --perfetto $d/trace.json --stl $d/stl --fragments-csv $d/fragments.csv \
        --record-fragments $d/frame.frag >/dev/null || fail "run $scene with $t threads failed"
      # without a fragment file or record only the fragments' timing records cross between the
      # threads (model/render/fragment.h, fragment_timing): the same outputs
      [ $t = 1 ] || { mkdir $d/lean && "$bumpsim" run --scene $scene --set frame.width=96 --set frame.height=80 \
        --set host.threads=$t --out $d/lean --vcd $d/lean/trace.vcd --perfetto $d/lean/trace.json --stl $d/lean/stl \
        >/dev/null || fail "run $scene with $t threads and no fragment file failed"; }
      for r in $d/report.json $(ls $d/lean/report.json 2>/dev/null); do
        /usr/bin/python3 -c 'import json, sys
r = json.load(open(sys.argv[1])); h = r.pop("host")
assert h["threads"] == int(sys.argv[2]), h["threads"]
json.dump(r, open(sys.argv[1] + ".less_host", "w"), sort_keys=True)' $r $t ||
          fail "$r: no host section or host.threads is not $t"
      done
    done
    [ "$(wc -l < $scene.t1/fragments.csv)" -gt 100 ] || fail "$scene: almost no fragments"
    for t in 2 7; do
      for f in frame.png report.json.less_host trace.vcd trace.json fragments.csv frame.frag \
               stl/bvf.stl stl/texture.stl stl/framebuffer.stl stl/depth.stl; do
        cmp -s $scene.t1/$f $scene.t$t/$f || fail "$scene: $f differs between 1 and $t threads"
      done
      for f in frame.png report.json.less_host trace.vcd trace.json \
               stl/bvf.stl stl/texture.stl stl/framebuffer.stl stl/depth.stl; do
        cmp -s $scene.t1/$f $scene.t$t/lean/$f || fail "$scene: $f differs between 1 and $t threads without a fragment file"
      done
    done
  done
  ;;
output_paths_are_safe)
  # An output path is never replaced by something else: a symlink keeps pointing at its file,
  # which gets the content; a device is written through; a folder is refused; two outputs on one
  # path are refused before anything runs (docs/pipeline.md).
  printf 'phi_a,theta_a,phi_n,theta_n\n0.1,0.2,0.3,0.4\n' > in.csv
  echo old > real.csv; ln -s real.csv link.csv
  "$bumpsim" rotate --algorithm paper --tables 10 --input in.csv --output link.csv >/dev/null || fail "rotate via a symlink"
  [ -L link.csv ] || fail "the symlink was replaced"
  grep -q phi_r real.csv || fail "the symlink's target did not get the output"
  "$bumpsim" rotate --algorithm paper --tables 10 --input in.csv --output /dev/null >/dev/null || fail "rotate to /dev/null"
  [ -c /dev/null ] || fail "/dev/null is no longer a device"
  if [ -c /dev/full ]; then
    expect_user_error none "/dev/full: write failed" -- rotate --algorithm paper --tables 10 --input in.csv --output /dev/full
    [ -c /dev/full ] || fail "/dev/full is no longer a device"
  fi
  mkdir folder.csv
  expect_user_error none "folder.csv: is a directory" -- rotate --algorithm paper --tables 10 --input in.csv --output folder.csv
  ln -s nowhere dangling.csv
  expect_user_error none "dangling.csv: a symbolic link to nothing" -- rotate --algorithm paper --tables 10 --input in.csv --output dangling.csv
  small="--set frame.width=16 --set frame.height=16"
  expect_user_error out "--vcd f and --perfetto f would write the same file" -- run $small --out out --vcd f --perfetto f
  [ -e f ] && fail "a trace file was written although the run was refused"
  expect_user_error out "--out out/report.json and --fragments-csv out/report.json" -- run $small --out out --fragments-csv out/report.json
  expect_user_error out "--perfetto out/bvf.stl and --stl out" -- run $small --out out --stl out --perfetto out/bvf.stl
  ;;
interrupted_run_leaves_nothing)
  # SIGINT, SIGTERM or SIGHUP while a frame is simulated (run, compare, replay): no temporary
  # file, no empty folder the run made, no private VCD folder is left
  # (testbench/config/atomic_file.h). The frame is large enough that the signal arrives during
  # the simulation: its outputs' temporary files exist by then.
  big="--preset exact-angular --set frame.width=4096 --set frame.height=4096"
  # A temporary folder of this test's own (beside its work folder): other tests running at the
  # same time make and remove their own private VCD folders in the shared /tmp.
  private_tmp="$(dirname "$PWD")/$test.tmpdir"
  rm -rf "$private_tmp" && mkdir "$private_tmp" || fail "mkdir $private_tmp"
  export TMPDIR="$private_tmp"
  interrupt() {  # interrupt SIGNAL COMMAND...: start it, wait for its temporary files, signal it
    local sig=$1; shift
    env --default-signal="$sig" "$bumpsim" "$@" >/dev/null 2>&1 &
    local pid=$! i
    for i in $(seq 1 600); do compgen -G "*.tmp.*" >/dev/null && break; sleep 0.05; done
    compgen -G "*.tmp.*" >/dev/null || fail "$sig: no temporary output appeared"
    kill -"$sig" "$pid"; wait "$pid"; local rc=$?
    [ $rc -gt 128 ] || fail "$sig: exit status $rc, expected death by the signal (the frame finished first?)"
    [ -z "$(ls -A)" ] || fail "$sig: left behind: $(ls -A | tr '\n' ' ')"
  }
  for sig in INT TERM HUP; do
    interrupt $sig run $big --out out --record-fragments r.frag --fragments-csv f.csv --vcd t.vcd --perfetto t.json --stl stl
  done
  # compare makes its --out folder just before the simulation: interrupted then, it leaves none.
  env --default-signal=TERM "$bumpsim" compare --a paper --b exact-angular --set frame.width=4096 \
    --set frame.height=4096 --out cmp >/dev/null 2>&1 &
  pid=$!
  for i in $(seq 1 600); do [ -d cmp ] && break; sleep 0.05; done
  [ -d cmp ] || fail "compare made no output folder"
  kill -TERM "$pid"; wait "$pid"; rc=$?
  [ $rc -gt 128 ] || fail "compare: exit status $rc, expected death by the signal"
  [ -z "$(ls -A)" ] || fail "compare: left behind: $(ls -A | tr '\n' ' ')"
  # replay: its traces' temporary files go, the record it reads stays
  mkdir rec && cd rec || fail "mkdir"
  "$bumpsim" run --set frame.width=1024 --set frame.height=1024 --out made --record-fragments ../r.frag >/dev/null ||
    fail "recording failed"
  rm -r made
  interrupt INT replay ../r.frag --out out --vcd t.vcd --perfetto t.json --stl stl --fragments-csv f.csv
  cd .. && [ -s r.frag ] || fail "the record was removed"
  [ -z "$(ls -A "$private_tmp")" ] || fail "a private VCD folder was left: $(ls -A "$private_tmp")"
  ;;
image_module_on_demand)
  # OpenImageIO (~266 shared libraries) is in libbumpsim_oiio.so, loaded on the first image read,
  # comparison or non-PNG write.
  ldd "$bumpsim" > ldd.txt || fail "ldd failed"
  grep -q OpenImageIO ldd.txt && fail "bumpsim links OpenImageIO at start: $(grep OpenImageIO ldd.txt)"
  LD_DEBUG=files "$bumpsim" --help > help.txt 2> ld_help.txt || fail "--help failed"
  grep -q 'libOpenImageIO\|libbumpsim_oiio' ld_help.txt && fail "--help loaded the image module"
  LD_DEBUG=files "$bumpsim" tables --index-bits 8 --out tables > /dev/null 2> ld_tables.txt || fail "tables failed"
  grep -q 'libbumpsim_oiio' ld_tables.txt && fail "tables loaded the image module"
  # frame.png is written through libpng (testbench/scene/png_writer.h): a run loads no image module
  LD_DEBUG=files "$bumpsim" run --set frame.width=16 --set frame.height=16 --out out > /dev/null 2> ld_run.txt ||
    fail "run failed"
  grep -q 'libbumpsim_oiio' ld_run.txt && fail "run loaded the image module to write frame.png"
  [ "$(head -c 4 out/frame.png | od -An -c | tr -d ' ')" = "211PNG" ] || fail "out/frame.png is not a PNG"
  # comparing images does load it, on first use
  LD_DEBUG=files "$bumpsim" compare --a paper --b kim --set frame.width=16 --set frame.height=16 --out cmp \
    > /dev/null 2> ld_compare.txt || fail "compare failed"
  grep -q 'libbumpsim_oiio' ld_compare.txt || fail "compare compared images without the image module"
  ;;
progress_terminal_only)
  # A frame of a few seconds (about 4 s on a quiet 2-core machine; progress shows after 1 s):
  # progress on a terminal (script gives the command a pty), none when stderr is a file; the same
  # frame either way.
  big="--preset exact-angular --set bvf.sampling=bilinear --set frame.width=2048 --set frame.height=2048"
  "$bumpsim" run $big --out file > /dev/null 2> stderr.txt || fail "run failed"
  grep -q 'of the blocks' stderr.txt && fail "progress printed to a file: $(cat stderr.txt)"
  script -qec "$bumpsim run $big --out tty" typescript.txt < /dev/null > /dev/null || fail "run in script failed"
  grep -q 'run: [0-9,]* fragments, [0-9]*% of the blocks, [0-9.]* M fragments/s, ETA [0-9]*:[0-9][0-9]' \
    typescript.txt || fail "no progress line on the terminal: $(tr '\r' '\n' < typescript.txt | head -5)"
  cmp -s file/frame.png tty/frame.png || fail "the frame differs with a terminal"
  ;;
trace_headers_escaped)
  # A scene path with a newline and a "$end" is written into trace headers escaped: the CSV keeps
  # its two comment lines, every .stl line is a comment or a request, the VCD has no stray line.
  name=$'odd\nname $end.toml'
  printf '[camera]\nwidth = 16\nheight = 16\n[[light]]\ntype = "directional"\ndirection = [0, 0, 1]\n[[object]]\ntype = "plane"\n' > "$name"
  "$bumpsim" run --scene "$name" --out out --fragments-csv f.csv --stl stl --vcd t.vcd >/dev/null || fail "run failed"
  [ "$(grep -c '^#' f.csv)" -eq 2 ] || fail "the CSV has $(grep -c '^#' f.csv) comment lines, expected 2"
  grep -q '^# .*odd\\nname' f.csv || fail "the CSV's comment does not carry the escaped name"
  head -3 f.csv | tail -1 | grep -q '^x,y' || fail "the CSV's third line is not its header: $(sed -n 3p f.csv)"
  for m in stl/*.stl; do
    bad=$(grep -vcE '^#|^[0-9]+: \([0-9]+\) (read|write) 0x[0-9a-f]+$' "$m")
    [ "$bad" -eq 0 ] || fail "$m has $bad lines that are neither comments nor requests"
  done
  grep -q '^name' t.vcd && fail "the VCD has a line made of the scene name"
  grep -qF 'odd\nname \x24end.toml' t.vcd || fail "the VCD's comment does not carry the escaped name"
  ;;
folders_as_inputs)
  # A folder given where a file is read is named as a folder, not "empty" or "missing".
  mkdir in.csv map.png rec.frag
  expect_user_error out.csv "in.csv: is a directory, not a CSV file" -- rotate --algorithm paper --tables 10 --input in.csv --output out.csv
  printf '[camera]\nwidth = 16\nheight = 16\n[[light]]\ntype = "directional"\ndirection = [0, 0, 1]\n[[material]]\nname = "m"\ncolor_texture = "map.png"\n[[object]]\ntype = "plane"\nmaterial = "m"\n' > s.toml
  expect_user_error out "map.png: is a directory, not an image file" -- run --scene s.toml --out out
  expect_user_error out "rec.frag: is a directory, not a fragment record" -- replay rec.frag --out out
  expect_user_error out "--diff-scale nan: must be a finite number" -- compare --a paper --b paper --diff-scale nan --out out
  ;;
non_utf8_paths)
  # A scene or configuration path that is not UTF-8 is refused before anything runs (it would be
  # written into report.json, compare.json and the trace headers); a UTF-8 one runs.
  plane='[camera]\nwidth = 16\nheight = 16\n[[light]]\ntype = "directional"\ndirection = [0, 0, 1]\n[[object]]\ntype = "plane"\n'
  latin1=$(printf 'sc\xe9ne.toml') utf8=$(printf 'sc\xc3\xa9ne.toml')
  printf "$plane" > "$latin1"; printf "$plane" > "$utf8"
  expect_user_error out "not valid UTF-8" "scene sc" -- run --scene "$latin1" --out out
  expect_user_error out "not valid UTF-8" -- compare --a paper --b kim --scene "$latin1" --out out
  printf '[vru]\nlatency = 3\n' > "$(printf 'c\xe9.toml')"
  expect_user_error out "--b" "not valid UTF-8" -- compare --a paper --b "$(printf 'c\xe9.toml')" --scene "$utf8" --out out
  "$bumpsim" run --scene "$utf8" --out ok >/dev/null || fail "a UTF-8 scene path was refused"
  grep -qF "$utf8" ok/report.json || fail "report.json does not name the scene"
  ;;
replay_record_inputs)
  # A record must be a regular file (it is read twice); a record whose scene file is gone names
  # the record, not --scene (the user gave none).
  printf '[camera]\nwidth = 16\nheight = 16\n[[light]]\ntype = "directional"\ndirection = [0, 0, 1]\n[[object]]\ntype = "plane"\n' > s.toml
  "$bumpsim" run --scene s.toml --out made --record-fragments r.frag >/dev/null || fail "recording failed"
  rm -r made
  "$bumpsim" replay r.frag --out out >/dev/null 2>stderr.txt || fail "replay failed: $(cat stderr.txt)"
  rm -r out
  cat r.frag | "$bumpsim" replay /dev/stdin --out out >/dev/null 2>stderr.txt; rc=$?
  [ $rc -eq 2 ] || fail "a record from a pipe: exit status $rc (stderr: $(cat stderr.txt))"
  grep -qF "/dev/stdin: is a pipe, a device or a socket, not a fragment record" stderr.txt || fail "pipe message: $(cat stderr.txt)"
  no_output_left out
  rm s.toml
  expect_user_error out "r.frag: the scene it was recorded from, \"s.toml\"" -- replay r.frag --out out
  grep -qF -- "--scene" stderr.txt && fail "the message blames --scene: $(cat stderr.txt)"
  ;;
cost_command)
  # bumpsim cost: the per-unit table as JSON agrees with the paper's counts; bad input is exit 2.
  "$bumpsim" cost --json > c.json || fail "cost --json failed"
  /usr/bin/python3 - c.json <<'PY' || fail "cost --json: $(cat c.json)"
import json, sys
j = json.load(open(sys.argv[1]))
vru, iu = j["units"]
assert (vru["unit"], vru["multipliers"], vru["adders"]) == ("vru", 6, 16), vru
assert sum(r["count"] for r in vru["roms"]) == 12, vru["roms"]
assert (iu["multipliers"], iu["adders"]) == (2, 13), iu
assert abs(j["area"] - vru["area"]["total"] - iu["area"]["total"]) < 1e-9
assert j["energy_per_fragment"]["total"] > 0
PY
  "$bumpsim" cost --preset cartesian --set cost.multiplier_area=2 --json > c2.json || fail "cost --preset failed"
  /usr/bin/python3 -c 'import json,sys; u=json.load(open(sys.argv[1]))["units"][0]; assert u["dividers"] == 6 and u["area"]["multipliers"] == 48, u' c2.json ||
    fail "cost --preset cartesian: $(cat c2.json)"
  "$bumpsim" cost --table1 > t1.txt || fail "cost --table1 failed"
  grep -q '^  Ours  .*setup .* 6    0    0   16   12    0 .* 6    0    0   16   12    0' t1.txt || fail "Ours setup row: $(grep Ours t1.txt)"
  grep -q 'E6' t1.txt || fail "the E6 difference is not explained"
  grep -Eiq '(^|[^a-z])(nan|inf)([^a-z]|$)' c.json t1.txt && fail "NaN or Inf printed"
  expect_user_error none "unknown preset" -- cost --preset nope
  expect_user_error none "cost.rom_area" -- cost --set cost.rom_area=-1
  # A run's report carries the cost section; its arithmetic energy is the report's own op counts
  # times the unit energies.
  "$bumpsim" run --scene fig11a --set frame.width=32 --set frame.height=32 --out r >/dev/null || fail "run failed"
  /usr/bin/python3 - r/report.json <<'PY' || fail "report.json cost section"
import json, sys
j = json.load(open(sys.argv[1]))
c, ops, legend = j["cost"], j["ops"], j["legend"]
want = (ops["multiplies"] * 3.1 + ops["adds"] * 0.1 + ops["divides"] * 3.1 + ops["square_roots"] * 1.55) * 1e-3
assert abs(c["energy"]["arithmetic"] - want) <= 1e-9 * want, (c, ops)
assert abs(c["energy"]["memory"] - j["bandwidth"]["total_bytes"] * 243.75e-3) < 1e-6
assert abs(c["energy"]["per_fragment"] * j["fragments"]["shaded"] - c["energy"]["frame"] * 1e3) < 1e-6
assert legend["cost.vru.area"]["unit"] == "mul32 areas" and legend["cost.energy.frame"]["unit"] == "nJ"
assert j["configuration"]["cost"]["rom_area"] == 0.25
PY
  ;;
*)
  fail "unknown test"
  ;;
esac
echo "ok ($test)"
