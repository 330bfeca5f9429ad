#!/usr/bin/env python3
"""No room but verify/results reads a run record by key (docs/design.md §4.3).

The keys of the run records (manifest.json, summary.json, a line of results.jsonl) are the
string literals of their one writer and reader in verify/results/src. A key read of one of them
-- .at("KEY"), .value("KEY", ...), .contains("KEY"), .find("KEY") or ["KEY"] used as a value --
in any other room's C++ (solver/, verify/, reports/, python/src) or in the Python package
(python/arcverify) is a second reader of that record, and fails this test, naming the file, the
line and the key. The other JSON documents the code reads by key are named below with why.

Usage: record_reads.py SOURCE_DIR          exit 0 clean, 1 with the reads found
       record_reads.py --planted SOURCE_DIR  the check can fail: a read planted in a copy of
                                             reports/run_report/report.cpp must be caught, naming it
"""
import pathlib
import re
import shutil
import sys
import tempfile

RECORD_SOURCES = ["manifest.cpp", "summary.cpp", "result_fields.cpp", "result_line.cpp"]
ROOMS = ["solver", "verify", "reports", "python/src", "python/arcverify"]
OWNER = "verify/results"
# Files that read another JSON document by key, and which one.
OTHER_DOCUMENTS = {
    # the candidate protocol's messages (docs/design.md §6): a hello, a case, a response
    "verify/candidates/src/candidate_protocol.cpp",
    "python/arcverify/candidate.py",
    # grid files (TOML nodes) and the grid's axes (a map of value lists)
    "verify/sweep/src/grid.cpp",
    # the registry of known findings (TOML)
    "verify/compare/src/known_findings.cpp",
    # `solve --format json`'s document, made in the same process
    "python/src/module.cpp",
    # the hunt's own records (docs/design.md §4.10): evaluations.jsonl's one writer and reader,
    # and hunt.json's document, made in the same process, that its page is drawn from
    "verify/hunt/src/evaluator.cpp",
    "reports/hunt/hunt_report.cpp",
}
# Literals of the records' sources that are no key (a message's words, a status).
KEY = re.compile(r'"([a-z][a-z0-9_]*)"')


def record_keys(root):
    keys = set()
    for name in RECORD_SOURCES:
        keys |= set(KEY.findall((root / OWNER / "src" / name).read_text()))
    return keys


def read_patterns(keys):
    alternatives = "|".join(sorted(re.escape(k) for k in keys))
    return [
        re.compile(r'\.(?:at|value|contains|find)\(\s*"(' + alternatives + r')"'),
        # ["KEY"] read: followed by a member, another index, a comparison, or the end of an
        # argument or initializer -- not by the assignment of a writer.
        re.compile(r'\["(' + alternatives + r')"\]\s*(?:\.|\[|==|!=|,|\)|\}|;)'),
    ]


def reads_in(root):
    patterns = read_patterns(record_keys(root))
    found = []
    for room in ROOMS:
        base = root / room
        if not base.exists():
            continue
        for path in sorted(base.rglob("*")):
            rel = path.relative_to(root).as_posix()
            if path.suffix not in (".cpp", ".hpp", ".py") or rel.startswith(OWNER + "/"):
                continue
            if rel in OTHER_DOCUMENTS:
                continue
            for number, line in enumerate(path.read_text().splitlines(), 1):
                if line.lstrip().startswith(("//", "#")):
                    continue
                for p in patterns:
                    for m in p.finditer(line):
                        found.append(f"{rel}:{number}: reads key '{m.group(1)}' of a run record")
    return found


def check(root):
    found = reads_in(root)
    for f in found:
        print(f)
    if found:
        print(f"record_reads: {len(found)} key reads of run records outside {OWNER}; read "
              "them through its typed readers (Manifest, Summary, ResultRow)")
        return 1
    print(f"record_reads: no room but {OWNER} reads a run record by key")
    return 0


def planted(root):
    with tempfile.TemporaryDirectory() as scratch:
        copy = pathlib.Path(scratch)
        for room in ROOMS + [OWNER]:
            if (root / room).exists():
                shutil.copytree(root / room, copy / room, dirs_exist_ok=True)
        if check(copy) != 0:
            print("record_reads --planted: the tree is not clean before the plant")
            return 1
        target = copy / "reports/run_report/report.cpp"
        target.write_text(target.read_text() +
                          '\nbool planted(const Json& s) { return s.at("verdict") == "PASS"; }\n')
        out_lines = reads_in(copy)
        if not any(l.startswith("reports/run_report/report.cpp:") and "'verdict'" in l for l in out_lines):
            print("record_reads --planted: the planted read of 'verdict' was not caught")
            return 1
    print("record_reads --planted: a planted key read is caught, naming file, line and key")
    return 0


if __name__ == "__main__":
    args = sys.argv[1:]
    if args and args[0] == "--planted":
        sys.exit(planted(pathlib.Path(args[1])))
    sys.exit(check(pathlib.Path(args[0])))
