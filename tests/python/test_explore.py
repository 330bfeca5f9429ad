"""examples/python/explore.py runs on a small run and writes a PNG of the run's numbers."""
import os
import subprocess
import sys

from conftest import SOURCE


def test_explore_writes_a_png_of_the_run(small_run, tmp_path):
    png = tmp_path / "explore.png"
    done = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", "explore.py"),
                           str(small_run), str(png)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "24 results, 12 cases" in done.stdout
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000
