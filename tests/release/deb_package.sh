#!/usr/bin/env bash
# The Debian package as a user gets it (cmake/package.cmake): `cpack -G DEB` from the build tree,
# its contents listed (dpkg-deb --contents) against what it must hold, its dependencies computed
# (dpkg-shlibdeps's libraries beside python3 and gnuplot), lintian without an error, then
# extracted (dpkg-deb -x) into a scratch root and used from there: `arcverify --version`, `arcverify
# solve` of the paper's example, `import arcverify`, the man page and the completion.
# PYTHON is the python3 the module was built for (the package's python3 dependency).
# Usage: deb_package.sh BUILD_DIR WORK_DIR VERSION PYTHON
set -euo pipefail
build=$1 work=$2 version=$3 python=$4
rm -rf "$work" && mkdir -p "$work"
fail() { echo "deb_package: $*" >&2; exit 1; }

(cd "$build" && cpack -G DEB -B "$work" >"$work/cpack.log" 2>&1) ||
  fail "cpack -G DEB failed: $(tail -5 "$work/cpack.log")"
deb=$work/arcverify_${version}_$(dpkg --print-architecture).deb
[ -f "$deb" ] || fail "cpack wrote no $deb: $(ls "$work")"

dpkg-deb --contents "$deb" | awk '{print $6}' >"$work/contents"
py=usr/lib/python3/dist-packages/arcverify
for f in usr/bin/arcverify usr/share/man/man1/arcverify.1.gz \
         usr/share/bash-completion/completions/arcverify \
         $py/__init__.py $py/candidate.py "$py/_core.cpython-*.so" \
         usr/lib/libarcverify_solver.a usr/include/arcverify/solver/certified.hpp \
         usr/lib/cmake/arcverify/arcverifyConfig.cmake \
         usr/lib/cmake/arcverify/arcverifyConfigVersion.cmake \
         usr/share/doc/arcverify/copyright usr/share/doc/arcverify/changelog.gz \
         usr/share/doc/arcverify/CHANGELOG.md.gz usr/share/doc/arcverify/README.md \
         usr/share/doc/arcverify/design.md usr/share/doc/arcverify/examples/candidates/closed_form.py; do
  grep -qx "\./${f//\*/.*}" "$work/contents" || fail "the package lacks /$f"  # * : the ABI tag
done
if grep -E '^\./(usr/local|build|_CPack)|CMakeCache|\.pyc$|/arcverify\.1$' "$work/contents"; then
  fail "the package holds the above, which is no installed file of it"
fi

depends=$(dpkg-deb --field "$deb" Depends)
for d in 'python3 (>= ' 'python3 (<< ' 'gnuplot-nox | gnuplot' 'libc6' 'coinor-libipopt' 'libnlopt'; do
  [[ $depends == *"$d"* ]] || fail "Depends lacks $d (dpkg-shlibdeps or cmake/package.cmake): $depends"
done

lintian --fail-on error "$deb" >"$work/lintian.log" 2>&1 ||
  fail "lintian reports an error: $(cat "$work/lintian.log")"

root=$work/root
dpkg-deb -x "$deb" "$root"
exe=$root/usr/bin/arcverify
said=$("$exe" --version)
[[ $said == "arcverify $version ("* ]] || fail "the packaged arcverify --version says: $said"
"$exe" solve --n 5 --tf 5 --phi 1 --c 1 --method closed_form,certified --format json >"$work/solve.json"
"$python" - "$work/solve.json" <<'EOF' || fail "the packaged arcverify solve of the paper's example"
import json, sys
rows = json.load(open(sys.argv[1]))
rows = rows if isinstance(rows, list) else rows["results"]
got = {r["method"]: r["s_max"] for r in rows}
# the paper's example, n = 5 (docs/design.md §2.1): s_max = 5/4 m, to the closed form's rounding
assert set(got) == {"closed_form", "certified"}, got
assert all(abs(s - 1.25) <= 1e-12 for s in got.values()), got
EOF
PYTHONPATH=$root/$py/.. PYTHONDONTWRITEBYTECODE=1 "$python" -c "
import arcverify, sys
assert arcverify.__file__.startswith('$root/'), arcverify.__file__
r = arcverify.solve(5, 5, 1, 1, methods=['closed_form'])[0]
assert abs(r['s_max'] - 1.25) <= 1e-12, r
" || fail "import arcverify from the package's python3 path"
man -l "$root/usr/share/man/man1/arcverify.1.gz" 2>/dev/null | grep -q "arcverify solve" ||
  fail "the packaged man page does not render with arcverify solve in it"
# bash-completion loads the file on demand; sourced by hand, it must complete a subcommand
completed=$(bash -c 'source "$1" && f=$(complete -p arcverify | sed -E "s/.*-F ([^ ]+).*/\1/") &&
  COMP_WORDS=(arcverify so) COMP_CWORD=1 && $f arcverify so arcverify && echo "${COMPREPLY[*]}"' \
  bash "$root/usr/share/bash-completion/completions/arcverify") || true
[ "$completed" = solve ] || fail "the packaged completion completes \"arcverify so\" to \"$completed\""
echo "deb_package: $(basename "$deb"), $(wc -l <"$work/contents") entries, lintian: $(grep -cE '^[EW]: ' "$work/lintian.log" || true) warnings"
