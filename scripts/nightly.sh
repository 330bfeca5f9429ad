#!/usr/bin/env bash
# One night of arcverify: run the grid, append the run to the history store, write the trend.
# Its exit code is the night's verdict: 0 pass; 1 new flags, an incomplete run, a regression
# step that tonight starts, or a mutant that survived; 2 bad input; 3 internal failure.
#
# Usage: scripts/nightly.sh [--grid FILE] [--root DIR] [--jobs N] [--fuzz SECONDS] [--mutate DAY]
#                           [--hunt SECONDS] [-- extra `arcverify run` args]
#   --root DIR   where runs/<UTC stamp>/, history.sqlite and trend/ live (default: ./nightly)
#   --fuzz S     also fuzz every reader S seconds with a fresh seed (CI replays a fixed one);
#                a finding fails the night and says how to land its input in the seed corpus
#   --mutate D   also run the mutation harness (scripts/mutate) on nights whose UTC ISO weekday
#                (date -u +%u: 1 Monday .. 7 Sunday) is D, or every night for D = daily; its
#                report is the run's mutation.json, its score (caught of killable) the run's
#                figure mutation_score in the store, before the trend; a survivor fails the night
#   --hunt S     also hunt the grid's box for S seconds with a fresh seed (design.md §4.10),
#                printed and kept in hunts/<UTC stamp>/hunt.json, and recorded in the store as
#                a run of the hunt's own series (its command holds the seed); a new finding
#                fails the night
#   ARCVERIFY    the arcverify executable (default: arcverify on PATH, else ./build/arcverify)
#   MUTATE       the harness command (default: python3 scripts/mutate of this checkout)
set -uo pipefail

grid="" root="nightly" jobs="" fuzz="" mutate="" hunt=""
while [ $# -gt 0 ]; do
  case "$1" in
    --grid) grid="$2"; shift 2 ;;
    --root) root="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --fuzz) fuzz="$2"; shift 2 ;;
    --mutate) mutate="$2"; shift 2 ;;
    --) shift; break ;;
    --hunt) hunt="$2"; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "nightly.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

arcverify="${ARCVERIFY:-}"
if [ -z "$arcverify" ]; then
  arcverify="$(command -v arcverify || true)"
  [ -n "$arcverify" ] || arcverify="$(dirname "$0")/../build/arcverify"
fi
[ -x "$arcverify" ] || { echo "nightly.sh: no arcverify executable at '$arcverify' (set ARCVERIFY)" >&2; exit 2; }
case "$mutate" in
  ''|daily|[1-7]) ;;
  *) echo "nightly.sh: --mutate '$mutate' is not a weekday 1..7 (date -u +%u) or daily" >&2; exit 2 ;;
esac

case "$hunt" in
  ''|*[!0-9]*) [ -z "$hunt" ] || { echo "nightly.sh: --hunt '$hunt' is not a number of seconds" >&2; exit 2; } ;;
esac

mkdir -p "$root/runs" || exit 2
db="$root/history.sqlite"
out="$root/runs/$(date -u +%Y%m%dT%H%M%SZ)"
args=(run --out "$out" --history "$db" --quiet)
[ -n "$grid" ] && args+=(--grid "$grid")
[ -n "$jobs" ] && args+=(--jobs "$jobs")
# Tonight against the last stored night, when there is one of this store.
if [ -f "$db" ] && "$arcverify" history list --db "$db" --last 1 | tail -n +2 | grep -q .; then
  args+=(--baseline-db "$db" --baseline-run latest)
fi

"$arcverify" "${args[@]}" "$@"
verdict=$?
echo "nightly.sh: run exit $verdict ($out)"
[ "$verdict" -ge 2 ] && exit "$verdict"

src="$(cd "$(dirname "$0")/.." && pwd)"  # this checkout: the harness and the fuzz tree

# Weekly (or as --mutate says): the mutation score of this revision, a figure of tonight's run.
mutated=0
if [ -n "$mutate" ] && { [ "$mutate" = daily ] || [ "$mutate" = "$(date -u +%u)" ]; }; then
  harness="${MUTATE:-python3 $src/scripts/mutate}"
  echo "nightly.sh: mutation harness ($harness), report $out/mutation.json"
  $harness --scratch "$root/mutate" --report "$out/mutation.json"
  harness_exit=$?
  echo "nightly.sh: mutation harness exit $harness_exit"
  [ "$harness_exit" -ge 2 ] && exit "$harness_exit"
  [ "$harness_exit" -ne 0 ] && mutated=1
  # Only a whole run's score is a figure: a harness stopped part-way (complete false) records none.
  score=$(python3 -c 'import json, sys; r = json.load(open(sys.argv[1])); k = r["caught"] + r["survived"]; print(r["caught"] / k if k and r.get("complete", True) else "")' "$out/mutation.json") || exit 3
  if [ -n "$score" ]; then
    "$arcverify" history figure --db "$db" --name mutation_score --value "$score" || exit 3
  else
    echo "nightly.sh: no mutation score recorded (the run was not whole: $out/mutation.json)"
  fi
fi

"$arcverify" history report --db "$db" --out "$root/trend" --force
trend=$?
echo "nightly.sh: trend exit $trend ($root/trend/trend.html)"
[ "$trend" -ge 2 ] && exit "$trend"

# A falsification search of the grid's box, a fresh seed each night (printed: a finding is
# reproduced from hunt.json's commands, or the whole hunt again with its seed).
hunted=0
if [ -n "$hunt" ]; then
  hunt_seed=$(( $(od -An -N4 -tu4 /dev/urandom) % 2147483647 + 1 ))
  hunt_out="$root/hunts/$(basename "$out")"
  hunt_args=(hunt --out "$hunt_out" --budget-s "$hunt" --evaluations 10000000 --seed "$hunt_seed"
             --history "$db" -q)
  [ -n "$grid" ] && hunt_args+=(--grid "$grid")
  echo "nightly.sh: hunting $hunt s, seed $hunt_seed ($hunt_out)"
  "$arcverify" "${hunt_args[@]}"
  hunt_exit=$?
  echo "nightly.sh: hunt exit $hunt_exit (seed $hunt_seed, $hunt_out/hunt.json)"
  [ "$hunt_exit" -ge 2 ] && exit "$hunt_exit"
  [ "$hunt_exit" -ne 0 ] && hunted=1
fi

fuzzed=0
if [ -n "$fuzz" ]; then
  case "$fuzz" in ''|*[!0-9]*) echo "nightly.sh: --fuzz '$fuzz' is not a number of seconds" >&2; exit 2 ;; esac
  seed=$(( $(od -An -N4 -tu4 /dev/urandom) % 2147483647 + 1 ))
  echo "nightly.sh: fuzzing each reader $fuzz s, seed $seed"
  if ! cmake -DSRC="$src" -DBIN="$root/fuzz" -P "$src/tests/sanitized_tree.cmake"; then
    echo "nightly.sh: the sanitized tree for fuzzing did not build ($root/fuzz)" >&2
    exit 2
  fi
  if ! cmake -DSRC="$src" -DBIN="$root/fuzz" -DSECONDS="$fuzz" -DSEED="$seed" \
      -P "$src/tests/fuzz/smoke.cmake"; then
    fuzzed=1
    echo "nightly.sh: fuzzing found an input (seed $seed): $(ls "$root"/fuzz/crash-* 2>/dev/null | tr '\n' ' ')"
    echo "nightly.sh: land it as a test: copy it into tests/fuzz/corpus/NAME/ (the smoke replays every seed)"
  fi
fi
[ "$verdict" -eq 0 ] && [ "$trend" -eq 0 ] && [ "$fuzzed" -eq 0 ] && [ "$mutated" -eq 0 ] &&
  [ "$hunted" -eq 0 ] && exit 0
exit 1
