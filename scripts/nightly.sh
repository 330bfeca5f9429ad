#!/usr/bin/env bash
# One night of arcverify: run the grid, append the run to the history store, write the trend.
# Its exit code is the night's verdict: 0 pass; 1 new flags, an incomplete run, or a regression
# step that tonight starts; 2 bad input; 3 internal failure.
#
# Usage: scripts/nightly.sh [--grid FILE] [--root DIR] [--jobs N] [-- extra `arcverify run` args]
#   --root DIR   where runs/<UTC stamp>/, history.sqlite and trend/ live (default: ./nightly)
#   ARCVERIFY    the arcverify executable (default: arcverify on PATH, else ./build/arcverify)
set -uo pipefail

grid="" root="nightly" jobs=""
while [ $# -gt 0 ]; do
  case "$1" in
    --grid) grid="$2"; shift 2 ;;
    --root) root="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --) shift; break ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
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
[ "$verdict" -eq 0 ] && [ "$trend" -eq 0 ] && exit 0
exit 1
