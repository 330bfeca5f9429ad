"""What stands in for git in a release (docs/design.md §9, "A release") is git's answer.

Usage: python3 release_manifest.py SOURCE_DIR WORK_DIR

In a git work tree: scripts/dist's tarball holds exactly its MANIFEST's files, MANIFEST is
`git ls-files` of HEAD with MANIFEST and REVISION, REVISION is HEAD's revision, and nothing under
a build directory; unpacked (no .git), the mutation harness's file list is MANIFEST, its revision
and the build's (verify/results/git_revision.cmake) are REVISION; without them (a bare `git
archive`) the revision is "unknown" and the harness refuses, naming MANIFEST.
In a release tree (no .git): every file its MANIFEST lists is there, and the harness's list and
the build's revision are MANIFEST's and REVISION's.
"""
import importlib.machinery
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import tarfile

source, work = (os.path.abspath(a) for a in sys.argv[1:3])
problems = []


def load_mutate(tree):
    """This tree's scripts/mutate, judging tree (the code under test, the tarball as its input)."""
    path = os.path.join(source, "scripts", "mutate")
    loader = importlib.machinery.SourceFileLoader("mutate", path)
    spec = importlib.util.spec_from_loader("mutate", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    module.ROOT = tree
    return module


def build_revision(tree):
    """The revision a build of tree compiles in (by this tree's script)."""
    header = os.path.join(work, "git_revision.hpp")
    if os.path.exists(header):
        os.remove(header)
    subprocess.run(["cmake", f"-DSRC={tree}", f"-DOUT={header}", "-P",
                    os.path.join(source, "verify/results/git_revision.cmake")], check=True)
    with open(header) as f:
        return re.search(r'return "([^"]*)"', f.read()).group(1)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def check_release_tree(tree, label):
    """tree (no .git) reads its MANIFEST and REVISION where git would be asked."""
    listed = read(os.path.join(tree, "MANIFEST")).splitlines()
    revision = read(os.path.join(tree, "REVISION")).strip()
    missing = [p for p in listed if not os.path.isfile(os.path.join(tree, p))]
    if missing:
        problems.append(f"{label}: MANIFEST lists {len(missing)} files not there: {missing[:3]}")
    mutate = load_mutate(tree)
    if mutate.tracked_files() != sorted(listed):
        problems.append(f"{label}: scripts/mutate's file list is not MANIFEST's")
    if mutate.revision() != revision:
        problems.append(f"{label}: scripts/mutate's revision {mutate.revision()} is not {revision}")
    if build_revision(tree) != revision:
        problems.append(f"{label}: the build's revision {build_revision(tree)} is not {revision}")
    return listed, revision


def git(*args):
    return subprocess.run(["git", "-C", source, *args], check=True, capture_output=True,
                          text=True).stdout


def check_dist():
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    tarball = subprocess.run([sys.executable, os.path.join(source, "scripts", "dist"), "--out",
                              work], check=True, capture_output=True, text=True).stdout.strip()
    prefix = os.path.basename(tarball)[: -len(".tar.gz")]
    with tarfile.open(tarball) as t:
        members = sorted(os.path.relpath(m.name, prefix) for m in t.getmembers() if m.isfile())
        t.extractall(work)
    tree = os.path.join(work, prefix)
    listed, revision = check_release_tree(tree, "the unpacked tarball")
    tracked = sorted(set(filter(None, git("ls-tree", "-r", "-z", "--name-only", "HEAD")
                                .split("\0"))) | {"MANIFEST", "REVISION"})
    if listed != tracked:
        differ = sorted(set(listed) ^ set(tracked))[:5]
        problems.append(f"MANIFEST is not git ls-files of HEAD: {differ}")
    if members != listed:
        differ = sorted(set(members) ^ set(listed))[:5]
        problems.append(f"the tarball's files are not MANIFEST's: {differ}")
    if revision != git("rev-parse", "--short=12", "HEAD").strip():
        problems.append(f"REVISION {revision} is not HEAD's")
    built = [m for m in members if re.match(r"(build|_CPack_Packages)[^/]*/|.*CMakeCache\.txt$", m)]
    if built:
        problems.append(f"the tarball holds a build tree's files: {built[:3]}")

    for name in ("MANIFEST", "REVISION"):  # a bare `git archive`
        os.remove(os.path.join(tree, name))
    if build_revision(tree) != "unknown":
        problems.append(f"without REVISION the build's revision is {build_revision(tree)}")
    try:
        load_mutate(tree).tracked_files()
        refused = None
    except SystemExit as e:
        refused = str(e.code)
    if not refused or "MANIFEST" not in refused:
        problems.append(f"without MANIFEST the harness did not refuse naming it: {refused!r}")
    return f"{len(members)} files, revision {revision}"


if os.path.isdir(os.path.join(source, ".git")) or os.path.isfile(os.path.join(source, ".git")):
    said = "scripts/dist: " + check_dist()
else:
    listed, revision = check_release_tree(source, "this release")
    said = f"this release: {len(listed)} files, revision {revision}"
if problems:
    print("release_manifest: " + "; ".join(problems))
    sys.exit(1)
print(f"release_manifest: {said}; MANIFEST and REVISION stand in for git")
