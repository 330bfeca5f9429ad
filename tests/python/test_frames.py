"""read_results, read_summary and history: DataFrames through the suite's own readers."""
import json
import shutil

import pytest

import arcverify
from conftest import run_cli


def test_results_one_row_per_line_and_nested_fields_flattened(small_run):
    lines = (small_run / "results.jsonl").read_text().splitlines()
    frame = arcverify.read_results(small_run)
    assert frame.shape[0] == len(lines) == 24  # 12 cases, 2 methods
    first = json.loads(lines[0])
    for key in ("case_id", "method", "status", "s_max", "case.n", "case.tf", "case.phi",
                "case.c", "options.samples"):
        assert key in frame.columns, key
    assert not any(isinstance(v, dict) for v in frame.iloc[0])
    row = frame[(frame.case_id == first["case_id"]) & (frame.method == first["method"])].iloc[0]
    assert row["case.n"] == first["case"]["n"] and row["s_max"] == first["s_max"]
    assert set(frame.method) == {"closed_form", "certified"}
    assert sorted(frame["case.n"].unique()) == [3, 4, 7]


def copy_of(run, tmp_path):
    target = tmp_path / "run"
    shutil.copytree(run, target)
    return target


def test_a_corrupt_line_names_results_jsonl_and_its_line(small_run, tmp_path):
    run = copy_of(small_run, tmp_path)
    lines = (run / "results.jsonl").read_text().splitlines(keepends=True)
    lines[4] = '{"case_id": "broken"\n'
    (run / "results.jsonl").write_text("".join(lines))
    with pytest.raises(ValueError, match=r"results\.jsonl:5: "):
        arcverify.read_results(run)


def test_a_torn_last_line_is_left_out_as_the_cli_does(small_run, tmp_path):
    run = copy_of(small_run, tmp_path)
    with open(run / "results.jsonl", "a") as f:
        f.write('{"case_id": "n3_tf1')  # a kill in the middle of a write: no newline
    assert arcverify.read_results(run).shape[0] == 24


def test_summary_one_row_per_method_in_the_reports_order(small_run):
    summary = json.loads((small_run / "summary.json").read_text())
    frame = arcverify.read_summary(small_run)
    assert list(frame.method) == list(summary["methods"])
    assert frame.shape == (len(summary["methods"]), 1 + len(summary["methods"]["certified"]))
    certified = frame[frame.method == "certified"].iloc[0]
    assert certified["results"] == summary["methods"]["certified"]["results"] == 12


def test_a_summary_with_a_mistyped_figure_is_refused_naming_the_key(small_run, tmp_path):
    # The typed reader (the one the history store and a baseline use), not key by key: a
    # figure of the wrong type is an error, not a column of strings.
    run = copy_of(small_run, tmp_path)
    summary = json.loads((run / "summary.json").read_text())
    summary["methods"]["certified"]["ok"] = "twelve"
    (run / "summary.json").write_text(json.dumps(summary))
    with pytest.raises(ValueError, match=r"summary\.json.*ok"):
        arcverify.read_summary(run)


def test_history_one_row_per_stored_run(small_run, tmp_path):
    db = tmp_path / "history.sqlite"
    run_cli("history", "add", "--db", str(db), str(small_run))
    frame = arcverify.history(db)
    assert frame.shape[0] == 1
    assert frame.iloc[0]["cases"] == 12 and frame.iloc[0]["results"] == 24
    assert any(c.startswith("versions.") for c in frame.columns)
    with pytest.raises(ValueError):
        arcverify.history(tmp_path / "none.sqlite")
