"""arcverify.candidate.serve: a Python function as a candidate, through the real protocol."""
import io
import json
import os

import arcverify.candidate
from conftest import SMALL_GRID, SOURCE, python_candidate, run_cli


def test_the_served_example_passes_a_run(tmp_path):
    grid = tmp_path / "grid.toml"
    grid.write_text(SMALL_GRID)
    example = os.path.join(SOURCE, "examples", "candidates", "closed_form.py")
    code, out, err = run_cli("run", "--grid", str(grid), "--out", str(tmp_path / "run"),
                             "--jobs", "1", "--quiet", "--candidate",
                             "mine=" + python_candidate(example), check=False)
    assert code == 0, out + err
    assert "candidate mine: PASS: 12 results" in out
    mine = [json.loads(l) for l in (tmp_path / "run" / "results.jsonl").read_text().splitlines()]
    mine = [r for r in mine if r["method"] == "mine"]
    assert len(mine) == 12 and all(r["status"] == "ok" for r in mine)
    manifest = json.loads((tmp_path / "run" / "manifest.json").read_text())
    assert manifest["candidates"][0]["hello"] == {"name": "closed_form.py", "version": "1.0"}


CRASHING = """
import arcverify.candidate

def fn(n, tf, phi, c):
    if n == 4:
        raise RuntimeError("no n = 4 here")
    kappa = phi * tf * tf / c
    theta2 = min(kappa ** 0.5 * ((n - 1.0) / (n - 2.0)) ** (n - 2), kappa / (n - 1.0))
    return -(n - 1.0) / (n * tf) * theta2 / tf ** (n - 1), theta2 / tf ** (n - 1)

arcverify.candidate.serve(fn, name="crashing", version="2")
"""


def test_a_crashing_fn_costs_only_its_case(tmp_path):
    script = tmp_path / "crashing.py"
    script.write_text(CRASHING)
    grid = tmp_path / "grid.toml"
    grid.write_text(SMALL_GRID)
    run_cli("run", "--grid", str(grid), "--out", str(tmp_path / "run"), "--jobs", "1",
            "--quiet", "--candidate", "crash=" + python_candidate(script), check=False)
    results = [json.loads(l) for l in (tmp_path / "run" / "results.jsonl").read_text().splitlines()]
    mine = {r["case_id"]: r for r in results if r["method"] == "crash"}
    assert len(mine) == 12
    for r in mine.values():
        if r["case"]["n"] == 4:
            assert r["status"] == "failed"
            assert "Traceback" in r["message"] and "no n = 4 here" in r["message"]
        else:
            assert r["status"] == "ok", r["message"]


def test_the_loop_answers_hello_tuples_dicts_and_failures_line_by_line():
    def fn(n, tf, phi, c):
        if n == 3:
            return {"lambda1": -1.0, "lambda2": 2.0, "s_max": 0.5}
        if n == 5:
            return float("nan"), 1.0  # not JSON: its case fails, with the reason
        return -0.5, 1.0

    requests = [{"hello": 1}, {"id": "a", "n": 3, "tf": 1, "phi": 1, "c": 1},
                {"id": "b", "n": 4, "tf": 1, "phi": 1, "c": 1},
                {"id": "c", "n": 5, "tf": 1, "phi": 1, "c": 1}]
    out = io.StringIO()
    arcverify.candidate.serve(fn, name="t", version="9",
                              stdin=io.StringIO("".join(json.dumps(r) + "\n" for r in requests)
                                                + "not json\n"),
                              stdout=out)
    answers = [json.loads(l) for l in out.getvalue().splitlines()]
    assert answers[0] == {"name": "t", "version": "9"}
    assert answers[1] == {"lambda1": -1.0, "lambda2": 2.0, "s_max": 0.5, "id": "a"}
    assert answers[2] == {"lambda1": -0.5, "lambda2": 1.0, "id": "b"}
    assert answers[3]["id"] == "c" and answers[3]["status"] == "failed"
    assert "Out of range float values are not JSON compliant" in answers[3]["message"]
    assert answers[4]["status"] == "failed" and len(answers) == 5
