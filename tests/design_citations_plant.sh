#!/usr/bin/env bash
# design_citations can fail: scripts/design-citations on a file with planted citations of
# sections and a rule that docs/design.md lacks (one broken across two comment lines) must exit 1
# and name each by file, line and section, and pass the citations beside them that exist. The
# sign is $s here, so that this file itself cites nothing that does not exist.
# Usage: design_citations_plant.sh SOURCE_DIR
set -uo pipefail
source_dir=$1
s=$(printf '\302\247')
scratch=$(mktemp -d "${TMPDIR:-/tmp}/arcverify-citations.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/docs"
cp "$source_dir/docs/design.md" "$source_dir/docs/science.md" "$scratch/docs/"
cat > "$scratch/planted.cpp" <<PLANT
// Exists: docs/design.md ${s}4.6, ${s}2.10 and ${s}8 rule 7; the paper's ${s}9 is not ours to check.
// Planted: docs/design.md ${s}4.99 and, in a list, ${s}2.11.
// Planted across lines (docs/design.md
// ${s}12), a rule ${s}8 rule 11, and science.md ${s}9.
PLANT
out=$(python3 "$source_dir/scripts/design-citations" --root "$scratch" planted.cpp 2>&1)
rc=$?
echo "$out"
[[ $rc -eq 1 ]] || { echo "design_citations_plant: exit $rc on planted citations, not 1"; exit 1; }
for want in "planted.cpp:2: docs/design.md ${s}4.99: there is no section ${s}4.99" \
            "planted.cpp:2: docs/design.md ${s}2.11: there is no section ${s}2.11" \
            "planted.cpp:4: docs/design.md ${s}12: there is no section ${s}12" \
            "planted.cpp:4: docs/design.md ${s}8 rule 11: there is no such rule" \
            "planted.cpp:4: docs/science.md ${s}9: there is no section ${s}9" \
            "5 of 8 citations"; do
  [[ $out == *"$want"* ]] || { echo "design_citations_plant: not said: $want"; exit 1; }
done
echo "design_citations_plant: every planted citation is named, the ones that exist pass"
