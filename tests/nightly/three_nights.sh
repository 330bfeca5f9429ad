#!/usr/bin/env bash
# CTest: scripts/nightly.sh three times against one store; the third night has a planted speed
# regression (fault_slow 20 ms a case; no result, no flag and no grid hash changes). Nights 1
# and 2 must exit 0 with no step; night 3 must exit 1, its run must still PASS, and the trend
# must mark the step at run 3 for fault_slow's median time, in trend.md and in trend.html
# (well-formed XHTML, one plot per figure, nothing fetched from the network). The weekly mutation
# run: night 1 runs with --mutate daily (a stand-in harness, MUTATE, writes its report) and its
# score becomes the run's mutation_score in the trend; night 2's --mutate names another weekday,
# so the harness does not run.
# Usage: three_nights.sh NIGHTLY_SH ARCVERIFY_WITH_FAULTS GRID WORKDIR
set -uo pipefail
nightly="$1" arcverify="$2" grid="$3" work="$4"
rm -rf "$work" && mkdir -p "$work"
fail() { echo "three_nights: FAIL: $*" >&2; exit 1; }

night() {  # night N [env...]: runs nightly.sh, its log in $work/nightN.log; echoes its exit code
  local n="$1"; shift
  # shellcheck disable=SC2086  # mutate_args: words
  env "$@" ARCVERIFY="$arcverify" MUTATE="$work/harness.sh" "$nightly" --grid "$grid" \
    --root "$work/nightly" --jobs 1 ${mutate_args[$n]} >"$work/night$n.log" 2>&1
  echo $?
}

# The stand-in harness: takes what nightly.sh passes (--scratch DIR --report FILE), counts its
# runs, and reports 40 of 41 killable mutants caught, 2 equivalent.
cat >"$work/harness.sh" <<'HARNESS'
#!/usr/bin/env bash
[ "$1" = --scratch ] && [ "$3" = --report ] || { echo "harness: bad arguments $*" >&2; exit 2; }
echo run >>"$(dirname "$0")/harness.runs"
echo '{"revision": "r", "date": "d", "machine": "m", "mutants": 43, "caught": 40, "survived": 1,
  "equivalent": 2, "not_applicable": 0, "seconds": 1, "results": []}' >"$4"
HARNESS
chmod +x "$work/harness.sh"
other_day=$(( $(date -u +%u) % 7 + 1 ))
mutate_args=("" "--mutate daily" "--mutate $other_day" "")

for n in 1 2; do
  rc=$(night "$n")
  [ "$rc" = 0 ] || { cat "$work/night$n.log"; fail "night $n exit $rc, expected 0"; }
  grep -q "No step" "$work/nightly/trend/trend.md" || fail "night $n: the trend marks a step"
  sleep 1  # runs are ordered by start time, to the second
done
[ "$(wc -l <"$work/harness.runs")" = 1 ] || fail "the harness ran other than once (night 1 only)"
ls "$work/nightly/runs/"*/mutation.json >/dev/null || fail "night 1 kept no mutation.json"
grep -q "| (run) | 97.56 % | – | 0 |" "$work/nightly/trend/trend.md" ||
  fail "trend.md shows no mutation score of 40 of 41 for night 1 (and none for night 2)"

rc=$(night 3 ARCVERIFY_FAULT_SLOW_MS=20)
cat "$work/night3.log"
[ "$rc" = 1 ] || fail "night 3 exit $rc, expected 1 (the planted regression)"
grep -q "nightly.sh: run exit 0" "$work/night3.log" || fail "night 3's run did not pass by itself"
grep -q "TREND REGRESSION: the latest run (#3" "$work/night3.log" || fail "no trend regression line"
md="$work/nightly/trend/trend.md"
grep -q "| fault_slow | median_time_s | #3 " "$md" || fail "trend.md has no step at run 3 for fault_slow"
steps=$(sed -n '/^## Steps/,/^## /p' "$md" | grep -c '^| [a-z]' || true)
[ "$steps" = 2 ] || fail "trend.md lists $((steps - 1)) steps, expected exactly the planted one"
html="$work/nightly/trend/trend.html"
xmllint --noout "$html" || fail "trend.html is not well-formed"
# One plot per figure with data: the grid has no certified reference, so no s_max error is
# measured; that figure is none ("–"), not a flat line at 0, and gets no plot.
# The mutation score, measured on night 1, has one.
plots=$(grep -c '<svg' "$html")
[ "$plots" = 4 ] || fail "trend.html has $plots plots, expected one per figure with data (4)"
errors=$(sed -n '/^## worst relative s_max error/,/^## /p' "$md" | grep -c '^| [a-z_]* | – | – |' || true)
[ "$errors" = 2 ] || fail "trend.md shows a worst s_max error where none was measured"
if grep -Eq '(src|href)="(https?:)?//' "$html"; then fail "trend.html fetches from the network"; fi
runs=$("$arcverify" history list --db "$work/nightly/history.sqlite" | tail -n +2 | wc -l)
[ "$runs" = 3 ] || fail "the store holds $runs runs, expected 3"
grep -q "baseline" "$work/nightly/runs/"*/report.md || fail "no night was diffed against the last"

# The three nights as a site (docs/design.md §7): the index shows the series' regression, run
# 3's page links its own report, the comparison of runs 2 and 3 names the step, and the feed has
# one entry, for it.
site="$work/site"
"$arcverify" history publish --db "$work/nightly/history.sqlite" --out "$site" \
  --runs-root "$work/nightly/runs" >"$work/publish.log" 2>&1
rc=$?
cat "$work/publish.log"
[ "$rc" = 1 ] || fail "publish exit $rc, expected 1 (the latest run starts a regression step)"
grep -q "fault_slow median_time_s at run 3" "$site/index.html" || fail "the index shows no regression"
grep -q 'href="../runs/3/report.html"' "$site/runs/3.html" || fail "run 3's page has no report link"
[ -s "$site/runs/3/report.html" ] || fail "run 3's report.html was not copied into the site"
grep -q "COMPARE WORSE: run 3 against run 2: regression fault_slow median_time_s" \
  "$site/compare/2-3.html" || fail "compare/2-3.html does not name the regression"
[ "$(grep -c '<entry>' "$site/regressions.xml")" = 1 ] || fail "the feed has other than one entry"
grep -q "<id>urn:arcverify:regression:[^<]*:fault_slow:median_time_s:run-3</id>" \
  "$site/regressions.xml" || fail "the feed's entry is not the planted step"
for page in "$site"/index.html "$site"/*/*.html; do
  xmllint --noout "$page" || fail "$page is not well-formed"
done
echo "three_nights: PASS"
