#!/usr/bin/env bash
# One night of arcverify: run the grid, append the run to the history store, write the trend.
# Its exit code is the night's verdict: 0 pass; 1 new flags, an incomplete run, or a regression
# step that tonight starts; 2 bad input; 3 internal failure.
#
# Usage: scripts/nightly.sh [--grid FILE] [--root DIR] [--jobs N] [--fuzz SECONDS]
#                           [-- extra `arcverify run` args]
#   --root DIR   where runs/<UTC stamp>/, history.sqlite and trend/ live (default: ./nightly)
#   --fuzz S     also fuzz every reader S seconds with a fresh seed (CI replays a fixed one);
#                a finding fails the night and says how to land its input in the seed corpus
#   ARCVERIFY    the arcverify executable (default: arcverify on PATH, else ./build/arcverify)
set -uo pipefail

grid="" root="nightly" jobs="" fuzz=""
while [ $# -gt 0 ]; do
  case "$1" in
    --grid) grid="$2"; shift 2 ;;
    --root) root="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --fuzz) fuzz="$2"; shift 2 ;;
    --) shift; break ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "nightly.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

arcverify="${ARCVERIFY:-}"
if [ -z "$arcverify" ]; then
  arcverify="$(command -v arcverify || true)"
  [ -n "$arcverify" ] || arcverify="$(dirname "$0")/../build/arcverify"
fi
[ -x "$arcverify" ] || { echo "nightly.sh: no arcverify executable at '$arcverify' (set ARCVERIFY)" >&2; exit 2; }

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

"$arcverify" history report --db "$db" --out "$root/trend"
trend=$?
echo "nightly.sh: trend exit $trend ($root/trend/trend.html)"
[ "$trend" -ge 2 ] && exit "$trend"

fuzzed=0
if [ -n "$fuzz" ]; then
  case "$fuzz" in ''|*[!0-9]*) echo "nightly.sh: --fuzz '$fuzz' is not a number of seconds" >&2; exit 2 ;; esac
  src="$(cd "$(dirname "$0")/.." && pwd)"
  seed=$(( $(od -An -N4 -tu4 /dev/urandom) % 2147483647 + 1 ))
  echo "nightly.sh: fuzzing each reader $fuzz s, seed $seed"
  if ! cmake -DSRC="$src" -DBIN="$root/fuzz" -DSECONDS="$fuzz" -DSEED="$seed" \
      -P "$src/tests/fuzz/smoke.cmake"; then
    fuzzed=1
    echo "nightly.sh: fuzzing found an input (seed $seed): $(ls "$root"/fuzz/crash-* 2>/dev/null | tr '\n' ' ')"
    echo "nightly.sh: land it as a test: copy it into tests/fuzz/corpus/NAME/ (the smoke replays every seed)"
  fi
fi
[ "$verdict" -eq 0 ] && [ "$trend" -eq 0 ] && [ "$fuzzed" -eq 0 ] && exit 0
exit 1
