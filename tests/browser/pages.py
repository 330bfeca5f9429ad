#!/usr/bin/env python3
"""The report pages opened in a real browser (headless Chromium).

Usage: tests/browser/pages.py ARCVERIFY SCRATCH_DIR

Makes the pages it checks: `arcverify run` on a small grid with the optimizers (report.html),
`arcverify paper` (paper.html), two runs in a history store (trend.html), and a run of 200,000
results (closed_form and certified on 100,000 cases). Each page is copied with a probe script
appended before </body> and opened with `chromium --headless --dump-dom`; the probe writes into
the page what the browser laid out, which the dumped DOM carries back:
  - every plot (<figure> with an <svg>) has a nonzero width and height;
  - every in-page link (href="#...") names an element of the page;
  - nothing was fetched: the page's resource entries are empty and no element has a src or href
    outside the page (the pages are self-contained);
  - the page loaded (loadEventEnd) within 5 s; for the 200,000-result run's page too.
A screenshot of each page is kept in SCRATCH_DIR/NAME.png. Exits 1 naming the page and what
failed; a missing Chromium fails (it is a tool the test needs).
"""
import json
import os
import re
import shutil
import subprocess
import sys
import time

EXE, SCRATCH = sys.argv[1], sys.argv[2]
LOAD_LIMIT_S = 5.0
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--hide-scrollbars"]

PROBE = """<script>
window.addEventListener('load', function () {
  (function () {
    var out = {plots: [], broken_links: [], external: [], resources: []};
    document.querySelectorAll('figure').forEach(function (f) {
      var svg = f.querySelector('svg');
      var r = svg ? svg.getBoundingClientRect() : {width: 0, height: 0};
      out.plots.push({id: f.id, width: r.width, height: r.height});
    });
    document.querySelectorAll('a[href^="#"]').forEach(function (a) {
      var id = decodeURIComponent(a.getAttribute('href').slice(1));
      if (!document.getElementById(id)) out.broken_links.push(a.getAttribute('href'));
    });
    document.querySelectorAll('[src], link[href], a[href]').forEach(function (e) {
      var v = e.getAttribute('src') || e.getAttribute('href');
      if (v && v.charAt(0) !== '#') out.external.push(v);
    });
    performance.getEntriesByType('resource').forEach(function (e) { out.resources.push(e.name); });
    var nav = performance.getEntriesByType('navigation')[0];
    out.load_ms = nav ? nav.loadEventStart : performance.now();
    var pre = document.createElement('pre');
    pre.id = 'arcverify-probe';
    pre.textContent = JSON.stringify(out);
    document.body.appendChild(pre);
  })();
});
</script>
"""


def fail(what):
    print(f"browser pages: FAILED: {what}")
    sys.exit(1)


def run(args, **kw):
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    return p.returncode, p.stdout


def chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    fail("chromium not found (scripts/setup-debian.sh installs Debian's chromium)")


def browse(browser, page, name):
    """The probe's findings on a copy of `page`, and a screenshot beside it."""
    with open(page, encoding="utf-8") as f:
        html = f.read()
    if "</body>" not in html:
        fail(f"{name}: no </body> in {page}")
    probed = os.path.join(os.path.dirname(page), f".probe-{name}.html")
    with open(probed, "w", encoding="utf-8") as f:
        f.write(html.replace("</body>", PROBE + "</body>", 1))
    profile = os.path.join(SCRATCH, f"chromium-{name}")
    shutil.rmtree(profile, ignore_errors=True)
    flags = CHROMIUM_FLAGS + [f"--user-data-dir={profile}"]
    code, dom = run([browser, *flags, "--dump-dom", "file://" + probed], timeout=120)
    match = re.search(r'<pre id="arcverify-probe">(.*?)</pre>', dom, re.S)
    if code != 0 or not match:
        fail(f"{name}: chromium exit {code}, no probe in the DOM:\n{dom[-2000:]}")
    shot = os.path.join(SCRATCH, f"{name}.png")
    run([browser, *flags, "--window-size=1300,2400", f"--screenshot={shot}", "file://" + page],
        timeout=120)
    if not os.path.exists(shot) or os.path.getsize(shot) < 1000:
        fail(f"{name}: no screenshot at {shot}")
    text = match.group(1).replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">")
    return json.loads(text.replace("&amp;", "&"))


def check(browser, page, name, plots_expected):
    found = browse(browser, page, name)
    flat = [p for p in found["plots"] if p["width"] <= 0 or p["height"] <= 0]
    if flat:
        fail(f"{name}: plots without a size: {flat}")
    if len(found["plots"]) < plots_expected:
        fail(f"{name}: {len(found['plots'])} plots, expected at least {plots_expected}")
    if found["broken_links"]:
        fail(f"{name}: in-page links to nothing: {found['broken_links'][:10]}")
    if found["external"] or found["resources"]:
        fail(f"{name}: fetches from outside the page: {found['external'][:5]} "
             f"{found['resources'][:5]}")
    load_s = found["load_ms"] / 1000.0
    if load_s > LOAD_LIMIT_S:
        fail(f"{name}: loaded in {load_s:.2f} s, past {LOAD_LIMIT_S} s")
    print(f"browser pages: {name}: {len(found['plots'])} plots laid out, links resolve, "
          f"nothing fetched, loaded in {load_s:.2f} s ({os.path.getsize(page)} bytes)")


def make(args, what):
    code, out = run([EXE, *args])
    if code not in (0, 1):
        fail(f"{what}: arcverify {' '.join(args)} exited {code}:\n{out[-2000:]}")


def grid(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


def main():
    browser = chromium()
    shutil.rmtree(SCRATCH, ignore_errors=True)
    os.makedirs(SCRATCH)
    small = grid(os.path.join(SCRATCH, "small.toml"), """[grid]
n = [3, 4, 6]
kappa = [0.5, 40.0, 4000.0]
tf = [1.0]
c = [1.0]
[run]
methods = ["closed_form", "paper_printed", "certified", "ipopt", "nlopt_slsqp", "nlopt_cobyla"]
""")
    big = grid(os.path.join(SCRATCH, "big.toml"), """[grid]
n = { range = [3, 52] }
kappa = { logspace = [0.01, 1e6, 2000] }
tf = [1.0]
c = [1.0]
[run]
methods = ["closed_form", "certified"]
""")
    db = os.path.join(SCRATCH, "history.sqlite")
    make(["run", "-q", "--grid", small, "--out", os.path.join(SCRATCH, "run1"), "--history", db],
         "the small run")
    make(["run", "-q", "--grid", small, "--out", os.path.join(SCRATCH, "run2"), "--history", db],
         "the second small run")
    make(["history", "report", "--db", db, "--out", os.path.join(SCRATCH, "trend")], "the trend")
    make(["paper", "--out", os.path.join(SCRATCH, "paper")], "the paper")
    t0 = time.time()
    make(["run", "-q", "--grid", big, "--out", os.path.join(SCRATCH, "big")], "the big run")
    print(f"browser pages: the 200,000-result run took {time.time() - t0:.0f} s")
    with open(os.path.join(SCRATCH, "big", "results.jsonl"), encoding="utf-8") as f:
        results = sum(1 for _ in f)
    if results != 200000:
        fail(f"the big run has {results} results, expected 200,000")
    check(browser, os.path.join(SCRATCH, "run1", "report.html"), "report", 5)
    check(browser, os.path.join(SCRATCH, "trend", "trend.html"), "trend", 1)
    check(browser, os.path.join(SCRATCH, "paper", "paper.html"), "paper", 1)
    check(browser, os.path.join(SCRATCH, "big", "report.html"), "report-200000", 3)
    print("browser pages: 4 passed, 0 failed")


if __name__ == "__main__":
    main()
