#!/usr/bin/env bash
# The release tarball passes its own tests where there is no git repository: scripts/dist writes
# arcverify-VERSION.tar.gz, it is unpacked into a scratch directory (git told not to look above it,
# GIT_CEILING_DIRECTORIES, as on a machine with no clone), configured, built and its fast tests
# run; its `arcverify --version` names the tarball's REVISION. A whole second build: behind
# ARCVERIFY_RELEASE_TESTS (tests/CMakeLists.txt), outside CI.
# Usage: release_tarball.sh SOURCE_DIR WORK_DIR VERSION [cmake configure arguments...]
set -euo pipefail
source=$1 work=$2 version=$3
shift 3
fail() { echo "release_tarball: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"

tarball=$(python3 "$source/scripts/dist" --out "$work")
[ "$(basename "$tarball")" = "arcverify-$version.tar.gz" ] || fail "scripts/dist wrote $tarball"
tar -xzf "$tarball" -C "$work"
tree=$work/arcverify-$version
export GIT_CEILING_DIRECTORIES=$work
if git -C "$tree" rev-parse --git-dir >/dev/null 2>&1; then
  fail "$tree is inside a git repository: the test needs one without"
fi
start=$SECONDS
cmake -S "$tree" -B "$tree/build" "$@" >"$work/configure.log" 2>&1 ||
  fail "configure failed: $(tail -20 "$work/configure.log")"
cmake --build "$tree/build" -j2 >"$work/build.log" 2>&1 || fail "build failed: $(tail -40 "$work/build.log")"
built=$((SECONDS - start))
said=$("$tree/build/arcverify" --version)
revision=$(cat "$tree/REVISION")
[ "$said" = "arcverify $version ($revision)" ] || fail "--version says \"$said\", not $revision"
ctest --test-dir "$tree/build" -L fast -j2 --output-on-failure >"$work/ctest.log" 2>&1 ||
  fail "the fast tests fail in the unpacked tarball: $(grep -E 'tests passed|Failed|\*\*\*' "$work/ctest.log")"
echo "release_tarball: $(basename "$tarball") built in ${built} s, $(grep 'tests passed' "$work/ctest.log") in $((SECONDS - start - built)) s; --version: $said"
