"""scripts/mutate's copy of the tree is the tree: a file that is not tracked (one deleted since
the last run, say) is removed from the copy, the copy's build directory is kept, and every
tracked file is there with its bytes, and the copy, no git checkout, has a release's MANIFEST
and REVISION (scripts/dist) in place of git. Usage: python3 mutate_scratch_in_sync.py SOURCE_DIR"""
import importlib.machinery
import importlib.util
import os
import sys
import tempfile

source = os.path.abspath(sys.argv[1])
loader = importlib.machinery.SourceFileLoader("mutate", os.path.join(source, "scripts", "mutate"))
spec = importlib.util.spec_from_loader("mutate", loader)
mutate = importlib.util.module_from_spec(spec)
loader.exec_module(mutate)

with tempfile.TemporaryDirectory(prefix="arcverify-mutate.") as dest:
    def write(rel, text):
        os.makedirs(os.path.dirname(os.path.join(dest, rel)), exist_ok=True)
        with open(os.path.join(dest, rel), "w") as f:
            f.write(text)

    write("tests/python/test_deleted_since.py", "assert False\n")  # no longer tracked
    write("stray.txt", "x\n")
    write("build/CMakeCache.txt", "the run's own\n")
    write("README.md", "stale bytes\n")  # tracked, changed since
    files = mutate.copy_tree(dest)
    problems = []
    for rel in ("tests/python/test_deleted_since.py", "stray.txt"):
        if os.path.exists(os.path.join(dest, rel)):
            problems.append(f"{rel}, not tracked, is still in the copy")
    if not os.path.isfile(os.path.join(dest, "build/CMakeCache.txt")):
        problems.append("the copy's build directory was removed")
    for rel in files:
        with open(os.path.join(source, rel), "rb") as a, open(os.path.join(dest, rel), "rb") as b:
            if a.read() != b.read():
                problems.append(f"{rel} differs from the tree")
    with open(os.path.join(dest, "MANIFEST")) as f:
        if f.read().splitlines() != sorted(set(files) | {"MANIFEST", "REVISION"}):
            problems.append("the copy's MANIFEST is not the tree's list")
    with open(os.path.join(dest, "REVISION")) as f:
        if f.read().strip() != mutate.revision():
            problems.append(f"the copy's REVISION is not {mutate.revision()}")
    if "README.md" not in files or not files:
        problems.append("the tree's list lacks README.md")
    if problems:
        print("mutate_scratch_in_sync: " + "; ".join(problems[:5]))
        sys.exit(1)
    print(f"mutate_scratch_in_sync: {len(files)} files copied, the untracked removed, build kept")
