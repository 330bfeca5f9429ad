#!/usr/bin/env python3
"""The cost of one arcverify.solve call from Python (not a test: a measure).

    PYTHONPATH=build/python python3 bench/python_solve.py [--repeats 15] [--calls 2000]

Times `solve(5, 5.0, 1.0, 1.0, methods=["closed_form"])` (the whole call: argument conversion,
the command's own solve function, the JSON result turned into a dict) in REPEATS batches of
CALLS calls and prints the median, the best and the worst of the per-call means, against the
target of 20 us a call. The module's other overheads are printed beside it: the C++ call alone
(methods given as the string the core takes) and a call that refuses its input.
"""
import argparse
import statistics
import time

import arcverify
from arcverify import _core


def per_call(fn, calls, repeats):
    fn()  # warm: the catalogue, the first allocation
    means = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        means.append((time.perf_counter() - start) / calls)
    return statistics.median(means), min(means), max(means)


def refused():
    try:
        arcverify.solve(2, 5.0, 1.0, 1.0, methods=["closed_form"])
    except ValueError:
        pass


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--calls", type=int, default=2000)
    args = parser.parse_args()
    rows = [
        ("solve(..., methods=['closed_form'])",
         lambda: arcverify.solve(5, 5.0, 1.0, 1.0, methods=["closed_form"])),
        ("_core.solve (no argument conversion)",
         lambda: _core.solve(5, 5.0, 1.0, 1.0, "closed_form", [], [])),
        ("a refused call (ValueError)", refused),
    ]
    print(f"median of {args.repeats} batches of {args.calls} calls; per call:")
    for name, fn in rows:
        median, best, worst = per_call(fn, args.calls, args.repeats)
        print(f"  {name:40} median {median * 1e6:7.2f} us  (best {best * 1e6:.2f}, "
              f"worst {worst * 1e6:.2f})")
    median = per_call(rows[0][1], args.calls, args.repeats)[0]
    verdict = "within" if median <= 20e-6 else "PAST"
    print(f"target: <= 20 us a call: {verdict} ({median * 1e6:.2f} us)")


if __name__ == "__main__":
    main()
