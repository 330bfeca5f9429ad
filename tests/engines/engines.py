#!/usr/bin/env python3
"""CTest: the job-engine recipes of examples/ run by simulation (the engines themselves cannot run
here; docs/design.md §4.4). Each recipe's files are parsed -- the Kubernetes manifests with
python3-yaml, the HTCondor submit files by their keys and the DAG by its lines --, the command each
task would run is taken from them and run for every index with the engine's variables set as the
engine sets them (JOB_COMPLETION_INDEX 0..N-1; $(Process) 0..N-1 expanded, `environment`
applied), the merge runs after, and the merged results must be the SAME as an unsharded sweep's
(scripts/compare-results). Also `--shard auto`'s refusals: no engine's variable, two engines', a
missing count, an index out of range.

Usage: engines.py ARCVERIFY SOURCE_DIR WORK_DIR
"""
import json
import os
import re
import shlex
import shutil
import subprocess
import sys

import yaml

ENGINE_VARIABLES = ["SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN",
                    "SLURM_ARRAY_TASK_MAX", "JOB_COMPLETION_INDEX", "HTCONDOR_PROCESS"]


def fail(message):
    sys.exit(f"engines: FAIL: {message}")


def clean_env(bin_dir, extra=None):
    env = {k: v for k, v in os.environ.items() if k not in ENGINE_VARIABLES}
    env["PATH"] = bin_dir + os.pathsep + env.get("PATH", "")
    env.update(extra or {})
    return env


def run(argv, env, cwd, expect=0):
    r = subprocess.run(argv, env=env, cwd=cwd, capture_output=True, text=True, timeout=300)
    if r.returncode != expect:
        fail(f"{argv} exit {r.returncode}, expected {expect}: {r.stdout}{r.stderr}")
    return r


def same_as_unsharded(source, bin_dir, grid, merged, work):
    whole = os.path.join(work, "unsharded")
    run(["arcverify", "sweep", "-q", "--grid", grid, "--jobs", "1", "--out", whole],
        clean_env(bin_dir), work)
    r = subprocess.run([os.path.join(source, "scripts", "compare-results"),
                        os.path.join(whole, "results.jsonl"),
                        os.path.join(merged, "results.jsonl")], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"{merged} differs from the unsharded sweep: {r.stdout}{r.stderr}")
    print(f"engines: {merged}: SAME as the unsharded sweep")


def kubernetes(source, bin_dir, work):
    folder = os.path.join(source, "examples", "kubernetes")
    docs = []
    for name in sorted(os.listdir(folder)):
        with open(os.path.join(folder, name), encoding="utf-8") as f:
            docs += [d for d in yaml.safe_load_all(f) if d]
    by_kind = {}
    for d in docs:
        by_kind.setdefault(d["kind"], []).append(d)
    config = by_kind["ConfigMap"][0]
    jobs = {j["metadata"]["name"]: j for j in by_kind["Job"]}
    sweep, merge = jobs["arcverify-sweep"], jobs["arcverify-merge"]
    if sweep["spec"].get("completionMode") != "Indexed":
        fail("the sweep Job is not an Indexed Job")
    claims = {c["metadata"]["name"] for c in by_kind["PersistentVolumeClaim"]}
    root = os.path.join(work, "kubernetes")
    mounts = {}  # mountPath -> the directory standing in for the volume

    def command(job):
        pod = job["spec"]["template"]["spec"]
        volumes = {v["name"]: v for v in pod["volumes"]}
        container = pod["containers"][0]
        for m in container["volumeMounts"]:
            v = volumes[m["name"]]
            if "persistentVolumeClaim" in v and v["persistentVolumeClaim"]["claimName"] not in claims:
                fail(f"volume {m['name']} claims no PersistentVolumeClaim of the manifests")
            local = os.path.join(root, m["name"])
            os.makedirs(local, exist_ok=True)
            if "configMap" in v:
                for key, text in config["data"].items():
                    with open(os.path.join(local, key), "w", encoding="utf-8") as f:
                        f.write(text)
            mounts[m["mountPath"]] = local
        words = container["command"] + container.get("args", [])
        text = shlex.join(words)
        for path, local in sorted(mounts.items(), key=lambda kv: -len(kv[0])):
            text = text.replace(path + "/", local + "/")
        return shlex.split(text)

    n = sweep["spec"]["completions"]
    argv = command(sweep)
    for index in range(n):
        run(argv, clean_env(bin_dir, {"JOB_COMPLETION_INDEX": str(index)}), root)
    run(command(merge), clean_env(bin_dir), root)
    grid = os.path.join(mounts["/grid"], "grid.toml")
    same_as_unsharded(source, bin_dir, grid, os.path.join(mounts["/runs"], "all"), root)


def submit_keys(path):
    """The submit file's `key = value` lines and its queue count (a number or a macro)."""
    keys, queue = {}, None
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            if line.lower().startswith("queue"):
                queue = line[5:].strip() or "1"
                continue
            key, _, value = line.partition("=")
            keys[key.strip().lower()] = value.strip()
    if queue is None:
        fail(f"{path}: no queue statement")
    return keys, queue


def expand(text, macros):
    return re.sub(r"\$\((\w+)\)", lambda m: macros[m.group(1).lower()], text)


def condor_jobs(path, bin_dir, cwd):
    keys, queue = submit_keys(path)
    count = int(expand(queue, keys))
    for process in range(count):
        macros = dict(keys, process=str(process), cluster="1")
        arguments = expand(keys["arguments"], macros)
        if not (arguments.startswith('"') and arguments.endswith('"')):
            fail(f"{path}: arguments not in the new (double-quoted) syntax")
        argv = [keys["executable"]] + shlex.split(arguments[1:-1])
        env = {}
        if "environment" in keys:
            for pair in shlex.split(expand(keys["environment"], macros)[1:-1]):
                name, _, value = pair.partition("=")
                env[name] = value
        run(argv, clean_env(bin_dir, env), cwd)
    return count


def htcondor(source, bin_dir, work):
    folder = os.path.join(source, "examples", "htcondor")
    root = os.path.join(work, "htcondor")
    os.makedirs(os.path.join(root, "runs"))
    grid = os.path.join(root, "grid.toml")
    with open(os.path.join(source, "examples", "kubernetes", "sweep-job.yaml")) as f:
        config = [d for d in yaml.safe_load_all(f) if d and d["kind"] == "ConfigMap"][0]
    with open(grid, "w", encoding="utf-8") as f:
        f.write(config["data"]["grid.toml"])
    jobs, order = {}, []
    with open(os.path.join(folder, "sweep.dag"), encoding="utf-8") as f:
        for line in f:
            words = line.split()
            if words and words[0] == "JOB":
                jobs[words[1]] = os.path.join(folder, words[2])
            elif words and words[0] == "PARENT":
                child = words.index("CHILD")
                order = words[1:child] + words[child + 1:]
    if not order or set(order) != set(jobs):
        fail("sweep.dag: every JOB must be in its PARENT ... CHILD line")
    counts = [condor_jobs(jobs[name], bin_dir, root) for name in order]
    print(f"engines: htcondor: {counts} jobs in the DAG's order {order}")
    same_as_unsharded(source, bin_dir, grid, os.path.join(root, "runs", "all"), root)


def refusals(bin_dir, work):
    grid = os.path.join(work, "htcondor", "grid.toml")
    cases = [
        ({}, [], "no job engine's index in the environment"),
        ({"JOB_COMPLETION_INDEX": "0"}, [], "--shard-count N (the number of tasks) is required"),
        ({"SLURM_ARRAY_TASK_ID": "2"}, [], "SLURM_ARRAY_TASK_COUNT is not"),
        ({"SLURM_ARRAY_TASK_ID": "1", "SLURM_ARRAY_TASK_COUNT": "2", "HTCONDOR_PROCESS": "0"}, [],
         "both SLURM_ARRAY_TASK_ID and HTCONDOR_PROCESS are set"),
        ({"JOB_COMPLETION_INDEX": "4"}, ["--shard-count", "4"], "gives shard 5/4, outside 1..4"),
        ({"HTCONDOR_PROCESS": "x"}, ["--shard-count", "4"], "HTCONDOR_PROCESS='x': must be"),
        ({"SLURM_ARRAY_TASK_ID": "1", "SLURM_ARRAY_TASK_COUNT": "2"}, ["--shard-count", "3"],
         "--shard-count 3: SLURM_ARRAY_TASK_COUNT says 2"),
    ]
    for n, (env, extra, message) in enumerate(cases):
        out = os.path.join(work, f"refused-{n}")
        r = run(["arcverify", "sweep", "-q", "--grid", grid, "--shard", "auto", *extra, "--out",
                 out], clean_env(bin_dir, env), work, expect=2)
        if message not in r.stderr or os.path.exists(out):
            fail(f"{env} {extra}: expected '{message}' and nothing written, got: {r.stderr}")
    r = run(["arcverify", "sweep", "-q", "--grid", grid, "--shard-count", "2", "--out",
             os.path.join(work, "refused-count")], clean_env(bin_dir), work, expect=2)
    if "goes with --shard auto" not in r.stderr:
        fail(f"--shard-count without --shard auto: {r.stderr}")
    # Slurm's recipe the same way: task K of N is shard K/N, recorded in the manifest as such.
    out = os.path.join(work, "slurm-2")
    run(["arcverify", "sweep", "-q", "--grid", grid, "--shard", "auto", "--out", out],
        clean_env(bin_dir, {"SLURM_ARRAY_TASK_ID": "2", "SLURM_ARRAY_TASK_COUNT": "3"}), work)
    with open(os.path.join(out, "manifest.json"), encoding="utf-8") as f:
        shard = json.load(f)["shard"]
    if shard != {"k": 2, "n": 3}:
        fail(f"the Slurm task's manifest records shard {shard}, expected 2/3")
    print("engines: --shard auto refusals and Slurm's variables: PASS")


def main():
    exe, source, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    bin_dir = os.path.join(work, "bin")
    os.makedirs(bin_dir)
    os.symlink(os.path.abspath(exe), os.path.join(bin_dir, "arcverify"))
    kubernetes(source, bin_dir, work)
    htcondor(source, bin_dir, work)
    refusals(bin_dir, work)
    print("engines: PASS")


if __name__ == "__main__":
    main()
