#!/usr/bin/env bash
# The figures of docs/performance.md in one run, so that the next person can see whether a change made things
# faster: the methods' Google Benchmark medians (with the targets of docs/performance.md),
# the default grid's wall time, the sweep's rate against its methods' own, Ipopt's median per
# case, MMA at the switch, ISRES, and the report's memory, time and file sizes. Not a test: it
# prints numbers, and says which targets it meets.
#
#   bash scripts/bench.sh [BUILD_DIR]       (default: build; a Release build of this checkout)
#   BENCH_ONLY=7 bash scripts/bench.sh      (section 7 alone: it needs nothing of the others)
#
# How long it takes on the machine of docs/performance.md is said there (section 6, the
# 3,000,000-result report, runs only with BENCH_BIG: see there). Scratch goes to a temporary
# directory that is removed however the script ends.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
exe=$build/arcverify
bench=$build/bench/bench_methods
for program in "$exe" "$bench"; do
  [[ -x $program ]] || { echo "bench.sh: $program is missing: build first (README)" >&2; exit 2; }
done
command -v python3 >/dev/null || { echo "bench.sh: python3 is missing (scripts/setup-debian.sh)" >&2; exit 2; }
only=${BENCH_ONLY:-}
[[ -z $only || $only == 7 ]] || { echo "bench.sh: BENCH_ONLY=$only: allowed: 7, or unset (every section)" >&2; exit 2; }
scratch=$(mktemp -d "${TMPDIR:-/tmp}/arcverify-bench.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

echo "# arcverify bench, $(date -u +%FT%TZ), $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo), $(uname -r); load $(cut -d' ' -f1-3 /proc/loadavg)"
echo

# The per-result figures of a results file, by method: results, sum and median of wall times.
digest() {
  python3 - "$@" <<'PY'
import json, statistics, sys
times = {}
for line in open(sys.argv[1]):
    r = json.loads(line)
    times.setdefault(r["method"], []).append(r["wall_time_s"])
for m, t in times.items():
    print(f"{m} {len(t)} {sum(t):.6f} {statistics.median(t):.9f}")
PY
}
figure() {  # figure FILE METHOD COLUMN: 2 results, 3 sum [s], 4 median [s]
  awk -v m="$2" -v c="$3" '$1 == m { print $c }' "$1"
}
verdict() {  # verdict NAME VALUE OP TARGET
  python3 -c "import sys; v, t = float(sys.argv[2]), float(sys.argv[4]); ok = v <= t if sys.argv[3] == '<=' else v >= t; print(f'{sys.argv[1]}: {v:.4g} (target {sys.argv[3]} {t:g}): ' + ('met' if ok else 'NOT met'))" "$@"
}

# Sections 1 to 6 (not indented: the if only skips them under BENCH_ONLY=7).
if [[ -z $only ]]; then
echo "## 1. Google Benchmark medians (3 repetitions)"
ARCVERIFY_BENCH_OPTIONS="certified.prove=0" "$bench" \
  --benchmark_filter='BM_method/(closed_form|certified|ipopt|nlopt_mma|nlopt_isres)$|BM_method_text|BM_bound_method|BM_physical_limit' \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>/dev/null |
  awk '/_median/ { printf "  %-50s %10s %s\n", $1, $2, $3 }' | tee "$scratch/bench.txt"
echo "  (BM_method: per case, the mean over 8 fixed cases; certified with prove = 0)"
# The targets of docs/performance.md: the bound methods alternate kappa = 25 and 1e4 (bench_methods.cpp).
median_of() {  # median_of NAME: the median's value in the benchmark's own unit
  awk -v name="$1" '$1 == name "_median" { print $2 }' "$scratch/bench.txt"
}
for degree in 5 7 10; do
  verdict "  general_poly, degree $degree [ms]" "$(median_of "BM_bound_method/general_poly/$degree")" "<=" 20
done
verdict "  limit_transcription, 200 intervals [ms]" "$(median_of BM_bound_method/limit_transcription/200)" "<=" 200
verdict "  physical_limit_normalized [ns]" "$(median_of BM_physical_limit_formula)" "<=" 1000
echo

echo "## 2. The default grid, --jobs 2 (run: sweep and report)"
start=$(date +%s.%N)
set +e
"$exe" run --out "$scratch/default" --jobs 2 -q >"$scratch/default.log" 2>&1
code=$?
set -e
wall=$(python3 -c "import sys, time; print(f'{time.time() - float(sys.argv[1]):.1f}')" "$start")
digest "$scratch/default/results.jsonl" >"$scratch/default.txt"
echo "  exit $code; $(grep -m1 -oE '(PASS|FAIL|INCOMPLETE)[^*]*' "$scratch/default/report.md")"
verdict "  default grid wall [s]" "$wall" "<=" 20
echo "  method time sums [s]: $(awk '{ printf "%s %.2f, ", $1, $3 }' "$scratch/default.txt")"
verdict "  nlopt_mma, all 2,160 cases [s]" "$(figure "$scratch/default.txt" nlopt_mma 3)" "<=" 2
echo "  nlopt_isres, all 2,160 cases [s]: $(figure "$scratch/default.txt" nlopt_isres 3) (docs/performance.md has its history)"
echo "  report.html $(stat -c %s "$scratch/default/report.html") B, junit.xml $(stat -c %s "$scratch/default/junit.xml") B"
echo

echo "## 3. Ipopt, median per case"
cat >"$scratch/mix.toml" <<'TOML'
# 48 mixed cases: 8 degrees x 6 kappa, both regimes, near the switch and far from it.
[grid]
n = [3, 4, 5, 6, 8, 12, 20, 30]
kappa = [0.01, 1.0, 25.0, 100.0, 1e3, 1e6]
tf = [1.0]
c = [1.0]
[run]
methods = ["ipopt"]
TOML
"$exe" sweep --grid "$scratch/mix.toml" --out "$scratch/mix" --jobs 1 -q 2>/dev/null
digest "$scratch/mix/results.jsonl" >"$scratch/mix.txt"
median_ms=$(python3 -c "import sys; print(float(sys.argv[1]) * 1e3)" "$(figure "$scratch/mix.txt" ipopt 4)")
verdict "  ipopt over the 48-case mix [ms]" "$median_ms" "<=" 3
bench_ms=$(awk '$1 ~ /BM_method\/ipopt_median/ { v = $2 } END { print v / 1e6 }' "$scratch/bench.txt")
verdict "  ipopt, Google Benchmark's 8 cases [ms]" "$bench_ms" "<=" 3
echo

echo "## 4. The sweep against its methods' own rate (closed_form + certified, prove = 0, 100,000 cases, one worker)"
# Five rounds, each Google Benchmark's rate of the two methods over the sweep's own cases, in its
# order (BM_grid_method, ARCVERIFY_BENCH_GRID), on each vCPU in turn (taskset), then the sweep,
# whose worker's vCPU is sampled while it runs, then the benchmark again: the two vCPUs of this
# machine can differ in speed for minutes at a time (the host's other load; docs/performance.md,
# The machine), and each drifts within seconds, so the sweep is held against the mean of the
# benchmark just before and just after it on its worker's vCPU. The medians of the rounds are
# printed. Each round's sweep is also held against the methods' own wall times in it, measured
# in the worker itself. Last, the sweep's own cost per result without its methods
# (BM_sweep_overhead: the same sweep with each method replaced by a replay of their results),
# which is what a change to the sweep moves.
cat >"$scratch/fast.toml" <<'TOML'
[grid]
n = { range = [3, 22] }
kappa = { logspace = [0.01, 1e6, 5000] }
tf = [1.0]
c = [1.0]
[run]
methods = ["closed_form", "certified"]
[options.certified]
prove = 0
TOML
cpus=$(nproc)
# Results/s of the two methods run one after the other on each case, on each vCPU: 2 / (sum of
# 1 / rate), one number per vCPU.
bench_on_each_vcpu() {
  for ((cpu = 0; cpu < cpus; ++cpu)); do
    ARCVERIFY_BENCH_GRID="$scratch/fast.toml" taskset -c "$cpu" "$bench" \
      --benchmark_filter='BM_grid_method/' --benchmark_repetitions=3 \
      --benchmark_report_aggregates_only=true --benchmark_out="$scratch/round.json" \
      --benchmark_out_format=json >/dev/null 2>&1
    python3 -c 'import json, sys
rows = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"]
print(round(len(rows) / sum(1 / b["items_per_second"] for b in rows)))' "$scratch/round.json"
  done
}
# The vCPU of each child of process $1, every 0.1 s until it ends, with shell builtins only:
# a `ps` for each sample would itself slow the sweep it watches.
mkfifo "$scratch/tick"
exec {tick}<>"$scratch/tick"
watch_worker_vcpu() {
  local children child stat fields
  while kill -0 "$1" 2>/dev/null; do
    children=
    read -r children <"/proc/$1/task/$1/children" 2>/dev/null || true
    for child in $children; do
      if read -r stat <"/proc/$child/stat" 2>/dev/null; then
        read -ra fields <<<"${stat##*) }"
        echo "${fields[36]}"  # field 39 of stat: the CPU it last ran on
      fi
    done
    read -rt 0.1 -u "$tick" || true
  done
}
for round in 1 2 3 4 5; do
  mapfile -t before < <(bench_on_each_vcpu)
  rm -rf "$scratch/fast" "$scratch/psr.txt"
  "$exe" sweep --grid "$scratch/fast.toml" --out "$scratch/fast" --jobs 1 2>"$scratch/fast.log" &
  sweep_pid=$!
  watch_worker_vcpu "$sweep_pid" >"$scratch/psr.txt"
  wait "$sweep_pid"
  mapfile -t after < <(bench_on_each_vcpu)
  worker_cpu=$(sort "$scratch/psr.txt" | uniq -c | sort -rn | awk 'NR == 1 { print $2 }')
  worker_cpu=${worker_cpu:-0}
  bench_rate=$(((before[worker_cpu] + after[worker_cpu]) / 2))
  sweep_rate=$(grep -oE '[0-9.]+ results/s' "$scratch/fast.log" | tail -1 | cut -d' ' -f1)
  digest "$scratch/fast/results.jsonl" >"$scratch/fast.txt"
  own_rate=$(awk '{ n += $2; s += $3 } END { printf "%.0f", n / s }' "$scratch/fast.txt")
  echo "$sweep_rate $own_rate $bench_rate" >>"$scratch/rounds.txt"
  echo "  round $round: sweep $sweep_rate results/s, its worker on vCPU $worker_cpu; the methods alone $own_rate by their wall times in the sweep, ${before[*]} before and ${after[*]} after it by Google Benchmark on the same cases on vCPU 0..$((cpus - 1))"
done
read -r sweep_rate own_ratio bench_ratio bench_rate < <(python3 - "$scratch/rounds.txt" <<'PY'
import statistics, sys
rounds = [[float(x) for x in line.split()] for line in open(sys.argv[1])]
print(statistics.median(r[0] for r in rounds), statistics.median(r[0] / r[1] for r in rounds),
      statistics.median(r[0] / r[2] for r in rounds), statistics.median(r[2] for r in rounds))
PY
)
echo "  median sweep ${sweep_rate} results/s"
verdict "  sweep / methods, by their wall times in the sweep (median of 5)" "$own_ratio" ">=" 0.8
verdict "  sweep / methods, by Google Benchmark on the same cases and vCPU (median of 5)" "$bench_ratio" ">=" 0.8
ARCVERIFY_BENCH_GRID="$scratch/fast.toml" "$bench" --benchmark_filter='BM_sweep_overhead' \
  --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$scratch/overhead.json" --benchmark_out_format=json >/dev/null 2>&1
python3 - "$scratch/overhead.json" "$bench_rate" <<'PY'
import json, sys
row = next(b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median")
overhead, method = row["per_result"] * 1e9, 1e9 / float(sys.argv[2])
print(f"  the sweep's own cost per result (BM_sweep_overhead, median of 5): {overhead:.0f} ns, "
      f"beside the methods' {method:.0f} ns: at most {method / (method + overhead):.3f} of their rate")
PY
echo

echo "## 5. The report of the 200,000 results of 4 (two methods), and of the default grid's 25,920 (twelve)"
for dir in "$scratch/fast" "$scratch/default"; do
  /usr/bin/time -f "%e %M" -o "$scratch/time.txt" "$exe" report "$dir" --out "$scratch/rep" --force >/dev/null 2>&1 || true
  read -r seconds kb < <(tail -n 1 "$scratch/time.txt")  # after "Command exited with ..." when not 0
  lines=$(wc -l <"$dir/results.jsonl")
  echo "  $lines results: ${seconds} s, peak RSS $((kb / 1024)) MB ($((kb * 1024 / lines)) B a result); report.html $(stat -c %s "$scratch/rep/report.html") B, junit.xml $(stat -c %s "$scratch/rep/junit.xml") B"
done
echo

echo "## 6. The report of 3,000,000 results (1e6 cases x closed_form, certified, nlopt_slsqp)"
# The sweep alone takes about 9 minutes here, so this one is asked for: BENCH_BIG=1 sweeps into
# the scratch directory; BENCH_BIG=DIR reports an earlier sweep of that grid in DIR.
if [[ -z ${BENCH_BIG:-} ]]; then
  echo "  not measured: BENCH_BIG=1 (about 10 minutes) or BENCH_BIG=DIR (an earlier sweep of it)"
else
  big=$BENCH_BIG
  if [[ $big == 1 ]]; then
    big=$scratch/big
    cat >"$scratch/big.toml" <<'TOML'
[grid]
n = { range = [3, 22] }
kappa = { logspace = [0.01, 1e6, 50000] }
tf = [1.0]
c = [1.0]
[run]
methods = ["closed_form", "certified", "nlopt_slsqp"]
TOML
    "$exe" sweep --grid "$scratch/big.toml" --out "$big" -q
  fi
  /usr/bin/time -f "%e %M" -o "$scratch/time.txt" "$exe" report "$big" --out "$scratch/bigrep" >/dev/null 2>&1 || true
  read -r seconds kb < <(tail -n 1 "$scratch/time.txt")  # after "Command exited with ..." when not 0
  echo "  $(wc -l <"$big/results.jsonl") results; report.html $(stat -c %s "$scratch/bigrep/report.html") B, junit.xml $(stat -c %s "$scratch/bigrep/junit.xml") B; $(grep -m1 -oE '(PASS|FAIL|INCOMPLETE)[^*]*' "$scratch/bigrep/report.md")"
  verdict "  report peak RSS [MB]" "$((kb / 1024))" "<=" 500
  verdict "  report wall [s]" "$seconds" "<=" 120
fi
echo
fi  # sections 1 to 6

echo "## 7. The hunt against the sweep (closed_form + certified, prove = 0, the default box, --jobs 2)"
# The same number of cases each, in five rounds (the machine's other load moves each round's
# figures by up to a factor of two): the default grid's 2160 swept, and a hunt of 2160
# evaluations (design.md §4.10), with --jobs 2 and, beside it, --jobs 1 (in process); cases judged
# per second by each command's wall time, and by each one's own clock (the sweep's summary line,
# hunt.json's wall_time_s), which leaves out the process's start and, for the hunt, its report
# (gnuplot's plot of every evaluation). The medians of the rounds.
hunt_own() { python3 -c "import json, sys; print(f\"{json.load(open(sys.argv[1]))['wall_time_s']:.3f}\")" "$1/hunt.json"; }
rm -f "$scratch/hunt_rounds.txt"
for round in 1 2 3 4 5; do
  rm -rf "$scratch/hunt_sweep" "$scratch/hunt" "$scratch/hunt1"
  /usr/bin/time -f "%e" -o "$scratch/sweep_time.txt" "$exe" sweep -q --methods closed_form,certified \
    -o certified.prove=0 --jobs 2 --out "$scratch/hunt_sweep" >/dev/null 2>"$scratch/hunt_sweep.log"
  /usr/bin/time -f "%e" -o "$scratch/hunt_time.txt" "$exe" hunt -q --methods closed_form \
    -o certified.prove=0 --evaluations 2160 --jobs 2 --out "$scratch/hunt" >/dev/null || true
  /usr/bin/time -f "%e" -o "$scratch/hunt1_time.txt" "$exe" hunt -q --methods closed_form \
    -o certified.prove=0 --evaluations 2160 --jobs 1 --out "$scratch/hunt1" >/dev/null || true
  sweep_results_per_s=$(grep -oE '[0-9.]+ results/s' "$scratch/hunt_sweep.log" | tail -1 | cut -d' ' -f1)
  # The sweep's own clock: 4320 results of two methods, so its cases/s are half its results/s.
  echo "$(tail -n 1 "$scratch/sweep_time.txt") $(tail -n 1 "$scratch/hunt_time.txt") $(tail -n 1 "$scratch/hunt1_time.txt") $(python3 -c "print(f'{4320 / $sweep_results_per_s:.3f}')") $(hunt_own "$scratch/hunt") $(hunt_own "$scratch/hunt1")" >>"$scratch/hunt_rounds.txt"
  read -r a b c d e f < <(tail -n 1 "$scratch/hunt_rounds.txt")
  echo "  round $round: sweep 2160 cases in $a s ($d s by its own clock); hunt 2160 evaluations in $b s ($e s), with --jobs 1 in $c s ($f s)"
done
read -r sweep_s hunt_s hunt1_s sweep_own hunt_own hunt1_own < <(python3 - "$scratch/hunt_rounds.txt" <<'PY'
import statistics, sys
rounds = [[float(x) for x in line.split()] for line in open(sys.argv[1])]
print(*(f"{statistics.median(r[i] for r in rounds):.3f}" for i in range(6)))
PY
)
echo "  medians: sweep $sweep_s s ($sweep_own s own), hunt $hunt_s s ($hunt_own s own), hunt --jobs 1 $hunt1_s s ($hunt1_own s own)"
verdict "  hunt's rate / sweep's rate, by their own clocks" "$(python3 -c "print($sweep_own / $hunt_own)")" ">=" 0.5
verdict "  hunt's rate / sweep's rate, by the commands' wall times" "$(python3 -c "print($sweep_s / $hunt_s)")" ">=" 0.5
echo "  with --jobs 1: $(python3 -c "print(f'{$sweep_own / $hunt1_own:.3g} by their own clocks, {$sweep_s / $hunt1_s:.3g} by wall times')")"
