#!/usr/bin/env bash
# scripts/evidence records only a whole mutation run as the score: a report that stopped
# (complete false) or covered some of the list (--only) is refused as bad input (exit 2, the
# document untouched) before anything runs; the same report, whole, is accepted (the script goes
# on to the quick sections, which here fail on a build that does not exist: exit 1).
# Usage: evidence_mutation_whole.sh SOURCE_DIR
set -uo pipefail
source_dir=$1
scratch=$(mktemp -d "${TMPDIR:-/tmp}/arcverify-evidence.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
report() {  # complete, listed, only
  cat > "$scratch/report.json" <<JSON
{"revision": "0", "date": "2026-01-01T00:00:00Z", "machine": "m", "mutants": 2, "listed": $2,
 "only": $3, "caught": 2, "survived": 0, "equivalent": 0, "not_applicable": 0, "seconds": 1,
 "complete": $1, "results": [{"id": "a", "file": "f", "verdict": "caught", "how": "by t", "seconds": 1},
                             {"id": "b", "file": "f", "verdict": "caught", "how": "by t", "seconds": 1}]}
JSON
}
echo "the document" > "$scratch/doc.md"
run() {
  python3 "$source_dir/scripts/evidence" --mutation "$scratch/report.json" --doc "$scratch/doc.md" \
    --build "$scratch/no-build" 2>&1
}
expect() {  # exit code, text of the output, what was given
  out=$(run)
  rc=$?
  [[ $rc -eq $1 ]] || { echo "$out"; echo "evidence_mutation_whole: $3: exit $rc, not $1"; exit 1; }
  [[ $out == *"$2"* ]] || { echo "$out"; echo "evidence_mutation_whole: $3: no '$2' in the output"; exit 1; }
  [[ $(cat "$scratch/doc.md") == "the document" ]] || { echo "evidence_mutation_whole: $3: the document was written"; exit 1; }
}
report false 2 '[]'
expect 2 "a stopped run" "a stopped report"
report true 3 '["a", "b"]'
expect 2 "a run of 2 of the 3 mutants listed" "an --only report"
report true 2 '[]'
expect 1 "no-build" "a whole report"
echo "evidence_mutation_whole: a stopped or partial run is refused, a whole one accepted"
