#!/usr/bin/env bash
# docs_current can fail: scripts/doc-tables --check on a copy of docs/reference.md with one
# generated block edited must exit 1 and name that block. Usage: docs_stale.sh SOURCE_DIR BINARY
set -uo pipefail
source_dir=$1 binary=$2
scratch=$(mktemp -d "${TMPDIR:-/tmp}/arcverify-docs.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
sed '/<!-- generated: exit-codes -->/a | 9 | `edited_by_hand` | a row no binary makes |' \
  "$source_dir/docs/reference.md" > "$scratch/reference.md"
cmp -s "$source_dir/docs/reference.md" "$scratch/reference.md" && { echo "no block edited"; exit 1; }
out=$(python3 "$source_dir/scripts/doc-tables" --check --allow-missing --binary "$binary" \
        --doc "$scratch/reference.md" 2>&1)
rc=$?
echo "$out"
[[ $rc -eq 1 ]] || { echo "docs_stale: --check exited $rc on an edited block, not 1"; exit 1; }
[[ $out == *"block 'exit-codes' is stale"* ]] || { echo "docs_stale: the stale block is not named"; exit 1; }
echo "docs_stale: an edited block is caught"
