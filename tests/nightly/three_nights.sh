#!/usr/bin/env bash
# CTest: scripts/nightly.sh three times against one store; the third night has a planted
# regression: a slowdown (fault_slow 20 ms a case; no grid hash changes) and a wrong answer
# (ARCVERIFY_FAULT_S_MAX_REL: fault_slow's λ1, λ2 and s_max 1e-6 too large on the cases with
# n = 5, which the checks flag against certified). Nights 1 and 2 must exit 0 with no step;
# night 3 must exit 1, its run too (its new flags), and the trend must mark the steps at run 3
# — fault_slow's median time and worst error, and nothing else —
# in trend.md and in trend.html (well-formed XHTML, one plot per figure, nothing fetched from
# the network). The weekly mutation run: night 1 runs with --mutate daily (a stand-in harness,
# MUTATE, writes its report) and its score becomes the run's mutation_score in the trend; night
# 2's --mutate names another weekday, so the harness does not run. Then `history publish` of the
# store (issue 35's "done when"): see the last part.
# Usage: three_nights.sh NIGHTLY_SH ARCVERIFY_WITH_FAULTS GRID WORKDIR
set -uo pipefail
export LC_ALL=C  # sort as Python sorts the summary's kinds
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

planted=(ARCVERIFY_FAULT_SLOW_MS=20 ARCVERIFY_FAULT_S_MAX_REL=1e-6)
rc=$(night 3 "${planted[@]}")
cat "$work/night3.log"
[ "$rc" = 1 ] || fail "night 3 exit $rc, expected 1 (the planted regression)"
grep -q "nightly.sh: run exit 1" "$work/night3.log" || fail "night 3's run did not fail by itself"
grep -q "TREND REGRESSION: the latest run (#3" "$work/night3.log" || fail "no trend regression line"
md="$work/nightly/trend/trend.md"
for figure in median_time_s worst_error; do
  grep -q "| fault_slow | $figure | #3 " "$md" || fail "trend.md has no $figure step at run 3"
done
steps=$(sed -n '/^## Steps/,/^## /p' "$md" | grep -c '^| [a-z]' || true)
[ "$steps" = 3 ] || fail "trend.md lists $((steps - 1)) steps, expected exactly the planted 2"
html="$work/nightly/trend/trend.html"
xmllint --noout "$html" || fail "trend.html is not well-formed"
# One plot per figure with data: ok rate, worst error, worst violation, median time, and the
# mutation score, measured on night 1.
plots=$(grep -c '<svg' "$html")
[ "$plots" = 5 ] || fail "trend.html has $plots plots, expected one per figure with data (5)"
if grep -Eq '(src|href)="(https?:)?//' "$html"; then fail "trend.html fetches from the network"; fi
runs=$("$arcverify" history list --db "$work/nightly/history.sqlite" | tail -n +2 | wc -l)
[ "$runs" = 3 ] || fail "the store holds $runs runs, expected 3"
grep -q "baseline" "$work/nightly/runs/"*/report.md || fail "no night was diffed against the last"

# The truth the site is held to: night 3's new flags by (method, kind), from its own summary.json.
run3=$(ls -d "$work/nightly/runs/"*/ | sort | tail -1)
python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
for k in sorted({(f["method"], f["kind"]) for f in s["flags"] if not f["known"]}): print(*k)' \
  "$run3/summary.json" >"$work/run3.kinds" || fail "no summary.json of night 3 in $run3"
[ -s "$work/run3.kinds" ] || fail "night 3 has no new flags: the planted wrong answer was not caught"
for kind in lambda1_error lambda2_error s_max_error; do
  grep -qx "fault_slow $kind" "$work/run3.kinds" || fail "no $kind flag against certified"
done
[ "$(wc -l <"$work/run3.kinds")" = 3 ] || fail "night 3 has other new flags: $(tr '\n' ';' <"$work/run3.kinds")"
if grep -qv '^fault_slow ' "$work/run3.kinds"; then fail "a method other than fault_slow flagged"; fi

# The three nights as a site (docs/design.md §7): the index shows the series' regression, run
# 3's page lists its new flags each with a reproduce command that, pasted, re-raises it, and
# links its own report; the comparison of runs 2 and 3 names the flags that appeared and the
# steps; the feed has an entry for each step and each new (method, kind), nothing else.
site="$work/site"
"$arcverify" history publish --db "$work/nightly/history.sqlite" --out "$site" \
  --runs-root "$work/nightly/runs" >"$work/publish.log" 2>&1
rc=$?
cat "$work/publish.log"
[ "$rc" = 1 ] || fail "publish exit $rc, expected 1 (the latest run starts a regression step)"
for figure in median_time_s worst_error; do
  grep -q "TREND REGRESSION: the latest run starts a step: [^<]*fault_slow $figure" \
    "$site/index.html" || fail "the index's verdict does not name fault_slow's $figure step"
done
grep -q "fault_slow [a-z_]* at run 3" "$site/index.html" || fail "the index shows no regression"
grep -q 'href="../runs/3/report.html"' "$site/runs/3.html" || fail "run 3's page has no report link"
[ -s "$site/runs/3/report.html" ] || fail "run 3's report.html was not copied into the site"
table="$(dirname "$0")/page_table.py"
python3 "$table" "$site/runs/3.html" "New flags" method kind reproduce >"$work/page3.flags" ||
  fail "run 3's page has no table of new flags"
cut -f1,2 "$work/page3.flags" | tr '\t' ' ' | sort -u | cmp -s - "$work/run3.kinds" ||
  fail "run 3's page lists other new flags than its summary.json: $(cut -f1,2 "$work/page3.flags" | sort -u | tr '\n' ';')"
pasted=0
while IFS=$'\t' read -r method kind command; do
  grep -q "^$method $kind\$" "$work/run3.pasted" 2>/dev/null && continue  # one of each kind
  echo "$method $kind" >>"$work/run3.pasted"
  printf '%s\n' "$command" >"$work/pasted.sh"
  # As a reader pastes it: from /, arcverify not on PATH, in the night's environment (the
  # planted fault is the environment's); and without the fault, the same command passes.
  out=$(env -i PATH=/usr/bin:/bin HOME=/ "${planted[1]}" bash -c "cd / && bash '$work/pasted.sh'" 2>&1)
  prc=$?
  [ "$prc" = 1 ] || fail "run 3's reproduce for $method $kind exits $prc, not 1: $command"$'\n'"$out"
  grep -q "FLAG $method $kind" <<<"$out" || fail "run 3's reproduce does not print FLAG $method $kind: $out"
  out=$(env -i PATH=/usr/bin:/bin HOME=/ bash -c "cd / && bash '$work/pasted.sh'" 2>&1)
  [ $? = 0 ] || fail "run 3's reproduce for $method $kind fails without the planted fault: $out"
  pasted=$((pasted + 1))
done <"$work/page3.flags"
[ "$pasted" = "$(wc -l <"$work/run3.kinds")" ] || fail "pasted $pasted reproduce commands, one per kind expected"
cmp="$site/compare/2-3.html"
grep -q "COMPARE WORSE: run 3 against run 2: new flags fault_slow [^<]*; regression [^<]*fault_slow median_time_s" \
  "$cmp" || fail "compare/2-3.html's verdict does not name the new flags and the slowdown"
python3 "$table" "$cmp" "Flags that appeared in B" method kind status >"$work/appeared" ||
  fail "compare/2-3.html has no table of the flags that appeared"
awk -F'\t' '$3 == "new" { print $1 " " $2 }' "$work/appeared" | sort -u | cmp -s - "$work/run3.kinds" ||
  fail "compare/2-3.html names other flags than night 3's new ones: $(tr '\n' ';' <"$work/appeared")"
feed="$site/regressions.xml"
xmllint --noout "$feed" || fail "regressions.xml is not well-formed"
entries=$(grep -c '<entry>' "$feed")
[ "$entries" = $((2 + $(wc -l <"$work/run3.kinds"))) ] ||
  fail "the feed has $entries entries, expected the 2 steps and one per new (method, kind)"
grep -q "<id>urn:arcverify:regression:[^<]*:fault_slow:median_time_s:run-3</id>" "$feed" ||
  fail "the feed has no entry for the planted slowdown"
while read -r method kind; do
  grep -q "<id>urn:arcverify:new-flags:[^<]*:$method:$kind:run-3</id>" "$feed" ||
    fail "the feed has no entry for run 3's new $method $kind flags"
done <"$work/run3.kinds"
for page in "$site"/index.html "$site"/*/*.html; do
  xmllint --noout "$page" || fail "$page is not well-formed"
done
echo "three_nights: PASS"
