#!/usr/bin/env python3
"""The nightly recipes of examples/nightly are checked, not just shipped.

Usage: tests/nightly/recipes.py SOURCE_DIR SCRATCH_DIR

- the systemd units pass `systemd-analyze verify` (their checkout paths pointed at SOURCE_DIR
  and the user at one that exists here, since the shipped ones name a placeholder user);
- the cron line has five time fields and a command;
- the GitHub Actions and GitLab CI files parse as YAML;
- every recipe runs scripts/nightly.sh with ARCVERIFY set, only with options nightly.sh takes,
  as the nightly_three_nights test runs it; the CI files build with the README's commands;
- every recipe runs the mutation harness weekly: --mutate with one ISO weekday (1..7).
Prints one line per recipe; exits 1 naming the first recipe that is wrong.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys

import yaml

SRC, SCRATCH = sys.argv[1], sys.argv[2]
NIGHTLY = os.path.join(SRC, "examples", "nightly")


def fail(what):
    print(f"nightly recipes: FAILED: {what}")
    sys.exit(1)


def nightly_options():
    """The options nightly.sh's parser takes (its case arms)."""
    with open(os.path.join(SRC, "scripts", "nightly.sh"), encoding="utf-8") as f:
        text = f.read()
    return set(re.findall(r"^\s+(--[a-z]+)\)", text, re.M))


def check_command(where, command):
    words = shlex.split(command)
    calls = [i for i, w in enumerate(words) if w.endswith("scripts/nightly.sh")]
    if not calls:
        fail(f"{where}: does not run scripts/nightly.sh: {command}")
    if not any(w.startswith("ARCVERIFY=") for w in words[: calls[0]]):
        fail(f"{where}: runs nightly.sh without ARCVERIFY=: {command}")
    known = nightly_options()
    for w in words[calls[0] + 1:]:
        if w.startswith("--") and w not in known:
            fail(f"{where}: nightly.sh does not take {w} (it takes {sorted(known)})")
    if "--root" not in words[calls[0] + 1:]:
        fail(f"{where}: nightly.sh without --root: {command}")
    after = words[calls[0] + 1:]
    day = after[after.index("--mutate") + 1] if "--mutate" in after[:-1] else None
    if day not in [str(d) for d in range(1, 8)]:
        fail(f"{where}: nightly.sh without --mutate WEEKDAY (the weekly mutation run): {command}")


def check_systemd():
    analyze = shutil.which("systemd-analyze")
    if not analyze:
        fail("systemd-analyze not found (scripts/setup-debian.sh installs systemd)")
    units = os.path.join(SCRATCH, "units")
    shutil.rmtree(units, ignore_errors=True)
    os.makedirs(units)
    for name in ("arcverify-nightly.service", "arcverify-nightly.timer"):
        with open(os.path.join(NIGHTLY, name), encoding="utf-8") as f:
            text = f.read()
        text = text.replace("/home/arcverify/arcverify", SRC)
        text = text.replace("/home/arcverify/nightly", os.path.join(SCRATCH, "nightly"))
        text = re.sub(r"^(User|Group)=.*$", r"\1=root", text, flags=re.M)
        with open(os.path.join(units, name), "w", encoding="utf-8") as f:
            f.write(text)
    service = os.path.join(units, "arcverify-nightly.service")
    p = subprocess.run([analyze, "verify", service, os.path.join(units, "arcverify-nightly.timer")],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0 or p.stdout.strip():
        fail(f"systemd-analyze verify: exit {p.returncode}\n{p.stdout}")
    with open(service, encoding="utf-8") as f:
        exec_start = re.search(r"^ExecStart=(.*)$", f.read(), re.M).group(1)
    with open(service, encoding="utf-8") as f:
        env = re.findall(r"^Environment=(.*)$", f.read(), re.M)
    check_command("arcverify-nightly.service", " ".join(env + [exec_start]))
    print("nightly recipes: systemd units verified")


def check_cron():
    with open(os.path.join(NIGHTLY, "crontab"), encoding="utf-8") as f:
        lines = [l for l in f.read().splitlines() if l.strip() and not l.startswith("#")]
    if len(lines) != 1:
        fail(f"crontab: {len(lines)} entries, expected 1")
    fields = lines[0].split(None, 5)
    if len(fields) != 6 or not all(re.fullmatch(r"[0-9*/,-]+", x) for x in fields[:5]):
        fail(f"crontab: not five time fields and a command: {lines[0]}")
    command = fields[5].split("&&")[-1].split(">>")[0]
    check_command("crontab", command)
    print("nightly recipes: cron line parsed")


def run_steps(doc):
    """Every shell line a CI file runs, whatever its layout."""
    found = []
    if isinstance(doc, dict):
        for key, value in doc.items():
            if key in ("run", "script") and isinstance(value, str):
                found.append(value)
            elif key == "script" and isinstance(value, list):
                found.extend(v for v in value if isinstance(v, str))
            else:
                found.extend(run_steps(value))
    elif isinstance(doc, list):
        for item in doc:
            found.extend(run_steps(item))
    return found


def check_ci(name):
    with open(os.path.join(NIGHTLY, name), encoding="utf-8") as f:
        try:
            doc = yaml.safe_load(f)
        except yaml.YAMLError as e:
            fail(f"{name}: not YAML: {e}")
    steps = run_steps(doc)
    if "bash scripts/setup-debian.sh" not in steps:
        fail(f"{name}: does not run scripts/setup-debian.sh")
    if not any("cmake --build build" in s for s in steps):
        fail(f"{name}: does not build")
    nightly = [s for s in steps if "scripts/nightly.sh" in s]
    if len(nightly) != 1:
        fail(f"{name}: {len(nightly)} steps run scripts/nightly.sh, expected 1")
    check_command(name, nightly[0])
    print(f"nightly recipes: {name} parsed")


check_systemd()
check_cron()
check_ci("github-actions.yml")
check_ci("gitlab-ci.yml")
print("nightly recipes: 4 passed, 0 failed")
