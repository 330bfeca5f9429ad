#!/usr/bin/env python3
"""The site of `history publish` opened in a real browser (headless Chromium).

Usage: tests/browser/site.py ARCVERIFY TEST_HISTORY SCRATCH_DIR

Makes the site of a 1,000-run store over three series (test_history's
publish/a_thousand_runs_over_three_series_publish, kept with `-- --site DIR`), then:
  - crawls it from index.html: every href and src of every page reached is relative and names a
    file of the site (no scheme, nothing outside), and every page of the site is reached;
  - opens one page of each kind (index, a series, a run, a comparison) with the probe of
    pages.py: every plot has a size, in-page links resolve, the browser fetched nothing;
  - parses regressions.xml as Atom 1.0 (xml.etree, against RFC 4287's required elements:
    feed/id, title, updated, author; each entry/id, title, updated, link), one entry per
    regression step or new flags that index.json lists, ids unique, newest first;
  - prints the time index.html took to load (docs/performance.md keeps it) and fails past 2 s.
Exits 1 naming the page and what failed; a missing Chromium fails.
"""
import html.parser
import json
import os
import subprocess
import sys
import urllib.parse
import xml.etree.ElementTree as ET

EXE, TEST_HISTORY, SCRATCH = sys.argv[1], sys.argv[2], sys.argv[3]
sys.argv = [sys.argv[0], EXE, SCRATCH]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pages  # noqa: E402  (the probe and the browser's flags)

INDEX_LIMIT_S = 2.0


class Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.links = []

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("href", "src") and value:
                self.links.append(value)


def crawl(site):
    seen, todo = set(), [os.path.join(site, "index.html")]
    while todo:
        page = todo.pop()
        if page in seen:
            continue
        seen.add(page)
        if not page.endswith(".html"):
            continue
        parser = Links()
        with open(page, encoding="utf-8") as f:
            parser.feed(f.read())
        for link in parser.links:
            target = urllib.parse.urlsplit(link)
            if target.scheme or target.netloc:
                pages.fail(f"{page}: a link outside the site: {link}")
            if not target.path:
                continue  # in-page: the probe checks those
            path = os.path.normpath(os.path.join(os.path.dirname(page), target.path))
            if not path.startswith(site + os.sep) or not os.path.isfile(path):
                pages.fail(f"{page}: {link} names no file of the site")
            todo.append(path)
    every = {os.path.join(d, f) for d, _, fs in os.walk(site) for f in fs if f.endswith(".html")}
    if every - seen:
        pages.fail(f"pages no link reaches: {sorted(every - seen)[:5]}")
    return len(seen)


ATOM = "{http://www.w3.org/2005/Atom}"


def check_feed(site):
    root = ET.parse(os.path.join(site, "regressions.xml")).getroot()
    if root.tag != ATOM + "feed":
        pages.fail(f"regressions.xml: root {root.tag}, not an Atom feed")
    for name in ("id", "title", "updated", "author"):
        if root.find(ATOM + name) is None:
            pages.fail(f"regressions.xml: the feed has no {name}")
    entries = root.findall(ATOM + "entry")
    for e in entries:
        for name in ("id", "title", "updated", "link"):
            if e.find(ATOM + name) is None:
                pages.fail(f"regressions.xml: an entry has no {name}")
        href = e.find(ATOM + "link").get("href")
        if not os.path.isfile(os.path.join(site, href)):
            pages.fail(f"regressions.xml: an entry links to {href}, no file of the site")
    with open(os.path.join(site, "index.json"), encoding="utf-8") as f:
        steps = json.load(f)["regressions"]
    ids = [e.find(ATOM + "id").text for e in entries]
    if ids != [s["id"] for s in steps] or len(set(ids)) != len(ids):
        pages.fail(f"regressions.xml: entries {ids} are not index.json's, newest first")
    updated = [e.find(ATOM + "updated").text for e in entries]
    if updated != sorted(updated, reverse=True):
        pages.fail("regressions.xml: entries not newest first")
    print(f"browser site: regressions.xml is Atom with {len(entries)} entries, index.json's")


def open_page(browser, page, name, plots_expected):
    found = pages.browse(browser, page, name)
    flat = [p for p in found["plots"] if p["width"] <= 0 or p["height"] <= 0]
    if flat or len(found["plots"]) < plots_expected:
        pages.fail(f"{name}: plots {found['plots']}, expected {plots_expected} with a size")
    if found["broken_links"]:
        pages.fail(f"{name}: in-page links to nothing: {found['broken_links'][:10]}")
    outside = [v for v in found["external"] if urllib.parse.urlsplit(v).scheme]
    if outside or found["resources"]:
        pages.fail(f"{name}: fetches: {outside[:5]} {found['resources'][:5]}")
    load_s = found["load_ms"] / 1000.0
    print(f"browser site: {name}: {len(found['plots'])} plots laid out, nothing fetched, loaded "
          f"in {load_s:.2f} s ({os.path.getsize(page)} bytes)")
    return load_s


def main():
    browser = pages.chromium()
    os.makedirs(SCRATCH, exist_ok=True)
    site = os.path.join(os.path.abspath(SCRATCH), "site")
    made = subprocess.run([TEST_HISTORY, "--run_test=publish/a_thousand_runs_over_three_series_publish",
                           "--", "--site", site], capture_output=True, text=True)
    print(made.stdout.strip())
    if made.returncode != 0:
        pages.fail(f"test_history could not make the site: {made.stdout}{made.stderr}")
    print(f"browser site: {crawl(site)} files reached from index.html, every link resolves")
    check_feed(site)
    index_s = open_page(browser, os.path.join(site, "index.html"), "site-index", 3)
    open_page(browser, os.path.join(site, "series", "g2.html"), "site-series", 1)
    open_page(browser, os.path.join(site, "runs", "1000.html"), "site-run", 0)
    open_page(browser, os.path.join(site, "compare", "997-1000.html"), "site-compare", 0)
    if index_s > INDEX_LIMIT_S:
        pages.fail(f"index.html of the 1,000-run store loaded in {index_s:.2f} s, past 2 s")
    print("browser site: PASS")


if __name__ == "__main__":
    main()
