#!/usr/bin/env python3
"""A notebook-style look at a run from Python: read it, summarize it, plot it.

    PYTHONPATH=build/python python3 examples/python/explore.py RUN_DIR [OUT.png]

Reads RUN_DIR's results.jsonl (arcverify.read_results) and, when there, its report's
summary.json (arcverify.read_summary); prints the per-method figures; plots each method's
relative s_max difference from the certified reference against kappa, one series per method,
into OUT.png (default RUN_DIR/explore.png). matplotlib's Agg backend: no display needed.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

import arcverify  # noqa: E402


def main(run_dir, png):
    results = arcverify.read_results(run_dir)
    print(f"{len(results)} results, {results.case_id.nunique()} cases, "
          f"methods: {', '.join(results.method.unique())}")
    if os.path.exists(os.path.join(run_dir, "summary.json")):
        summary = arcverify.read_summary(run_dir)
        print(summary[["method", "results", "ok", "worst_error", "median_time_s"]]
              .to_string(index=False))

    results["kappa"] = results["case.phi"] * results["case.tf"] ** 2 / results["case.c"]
    reference = (results[(results.method == "certified") & (results.status == "ok")]
                 .set_index("case_id")["s_max"])
    ok = results[(results.status == "ok") & (results.method != "certified")].copy()
    ok["reference"] = ok.case_id.map(reference)
    ok = ok.dropna(subset=["reference", "s_max"])
    # |difference| floored at 1e-17 so that an exact agreement stays on the log axis
    ok["error"] = ((ok.s_max - ok.reference).abs() / ok.reference.abs()).clip(lower=1e-17)

    figure, axes = plt.subplots(figsize=(7, 4.5))
    for method, rows in ok.groupby("method"):
        axes.scatter(rows.kappa, rows.error, s=12, label=method)
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("kappa = phi tf^2 / c")
    axes.set_ylabel("|s_max - certified| / certified")
    axes.set_title(f"{os.path.basename(os.path.abspath(run_dir))}: against the certified reference")
    if len(ok):
        axes.legend()
    figure.tight_layout()
    figure.savefig(png, dpi=100)
    print(f"wrote {png}")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: explore.py RUN_DIR [OUT.png]")
    main(sys.argv[1], sys.argv[2] if len(sys.argv) == 3 else os.path.join(sys.argv[1], "explore.png"))
