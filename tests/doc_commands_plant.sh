#!/usr/bin/env bash
# scripts/doc-commands can fail: on a planted tour (tests/data/doc_commands_plant.md) it must
# exit 1 naming exactly the command that exits other than documented (line 8) and the one whose
# documented output is absent (line 10), and pass the others: the documented exit 2 (line 13),
# the output present (line 5) and the runnable block (line 21); the line outside the tour is no
# command. Usage: doc_commands_plant.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
source_dir=$1 build_dir=$2
out=$(python3 "$source_dir/scripts/doc-commands" --source "$source_dir" --build "$build_dir" \
  --file tests/data/doc_commands_plant.md 2>&1)
code=$?
echo "$out"
fail() { echo "doc_commands_plant: $1"; exit 1; }
[ "$code" -eq 1 ] || fail "exit $code, expected 1"
failed=$(grep '^FAIL' <<<"$out" | sed -E 's/^FAIL [^:]+:([0-9]+):.*/\1/' | tr '\n' ' ')
[ "$failed" = "8 10 " ] || fail "failed lines '$failed', expected '8 10 '"
passed=$(grep '^ok' <<<"$out" | sed -E 's/^ok +[^:]+:([0-9]+):.*/\1/' | tr '\n' ' ')
[ "$passed" = "5 13 21 " ] || fail "passed lines '$passed', expected '5 13 21 '"
grep -q '^3 passed, 2 failed$' <<<"$out" || fail "no closing count '3 passed, 2 failed'"
echo "doc_commands_plant: the planted faults are named, the rest pass"
