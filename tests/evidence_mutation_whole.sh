#!/usr/bin/env bash
# scripts/evidence records only a whole mutation run of tests/mutations/mutants.toml as it is as
# the score: a report that stopped (complete false), that ran some mutants (--only), or whose
# mutants are not the list's (one missing, one not listed) is refused as bad input (exit 2, the
# document untouched) before anything runs; a whole run of the list is accepted (the script goes
# on to the quick sections, which here fail on a build that does not exist: exit 1).
# Usage: evidence_mutation_whole.sh SOURCE_DIR
set -uo pipefail
source_dir=$1
scratch=$(mktemp -d "${TMPDIR:-/tmp}/arcverify-evidence.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
report() {  # complete, only (JSON), drop the first listed mutant (0/1), add one (0/1)
  python3 - "$source_dir/tests/mutations/mutants.toml" "$scratch/report.json" "$@" <<'PY'
import json, sys, tomllib
listed, out, complete, only, drop, add = sys.argv[1:]
ids = [m["id"] for m in tomllib.load(open(listed, "rb"))["mutant"]][int(drop):]
ids += ["not-in-the-list"] * int(add)
results = [{"id": i, "file": "f", "verdict": "caught", "how": "by t", "seconds": 1} for i in ids]
json.dump({"revision": "0", "date": "2026-01-01T00:00:00Z", "machine": "m", "mutants": len(ids),
           "listed": len(ids), "only": json.loads(only), "caught": len(ids), "survived": 0,
           "equivalent": 0, "not_applicable": 0, "seconds": 1, "complete": complete == "true",
           "results": results}, open(out, "w"))
PY
}
echo "the document" > "$scratch/doc.md"
expect() {  # exit code, text of the output, what was given
  out=$(python3 "$source_dir/scripts/evidence" --mutation "$scratch/report.json" \
          --doc "$scratch/doc.md" --build "$scratch/no-build" 2>&1)
  rc=$?
  [[ $rc -eq $1 ]] || { echo "$out"; echo "evidence_mutation_whole: $3: exit $rc, not $1"; exit 1; }
  [[ $out == *"$2"* ]] || { echo "$out"; echo "evidence_mutation_whole: $3: no '$2' in the output"; exit 1; }
  [[ $(cat "$scratch/doc.md") == "the document" ]] || { echo "evidence_mutation_whole: $3: the document was written"; exit 1; }
}
report false '[]' 0 0
expect 2 "a stopped run" "a stopped report"
report true '["x"]' 0 0
expect 2 "a run of some mutants (--only)" "an --only report"
report true '[]' 1 0
expect 2 "not a run of tests/mutations/mutants.toml as it is (not judged: " "a report without a listed mutant"
report true '[]' 0 1
expect 2 "not listed: not-in-the-list" "a report with a mutant not listed"
report true '[]' 0 0
expect 1 "no-build" "a whole report"
echo "evidence_mutation_whole: a stopped, partial or other list's run is refused, a whole one accepted"
