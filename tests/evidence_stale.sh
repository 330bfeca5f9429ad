#!/usr/bin/env bash
# evidence_current can fail, and fails only for what it checks: scripts/evidence --check against
# docs/evidence.md itself passes; a copy with one line added inside a quick section must exit 1
# and name that section; a copy with the header's date and a slow section edited still passes
# (they are not compared). Usage: evidence_stale.sh SOURCE_DIR
set -uo pipefail
source_dir=$1
doc=$source_dir/docs/evidence.md
scratch=$(mktemp -d "${TMPDIR:-/tmp}/arcverify-evidence.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
check() { python3 "$source_dir/scripts/evidence" --check --fresh "$doc" --doc "$1" 2>&1; }

cp "$doc" "$scratch/same.md"
out=$(check "$scratch/same.md") || { echo "$out"; echo "evidence_stale: an unedited copy is called stale"; exit 1; }

sed '/<!-- end: optimizers-random -->/i | nlopt_hand | 1/1 | 0 | 0 | edited by hand |' "$doc" > "$scratch/edited.md"
cmp -s "$doc" "$scratch/edited.md" && { echo "evidence_stale: no section edited"; exit 1; }
out=$(check "$scratch/edited.md")
rc=$?
echo "$out"
[[ $rc -eq 1 ]] || { echo "evidence_stale: --check exited $rc on an edited section, not 1"; exit 1; }
[[ $out == *"section 'optimizers-random' is stale"* ]] || { echo "evidence_stale: the stale section is not named"; exit 1; }

sed -e 's/^- Quick sections generated: .*/- Quick sections generated: 1999-01-01 00:00 UTC, revision 0/' \
    -e '/<!-- end: soak -->/i an edited line of a slow section' "$doc" > "$scratch/slow.md"
cmp -s "$doc" "$scratch/slow.md" && { echo "evidence_stale: header and soak not edited"; exit 1; }
out=$(check "$scratch/slow.md") || { echo "$out"; echo "evidence_stale: the header or a slow section is compared"; exit 1; }
echo "evidence_stale: an edited quick section is caught, the header and slow sections are not compared"
