#!/usr/bin/env python3
"""Test only: an arcverify candidate (protocol 1) planted to fail above one kappa: the corrected
closed form's coefficients, scaled by FACTOR where kappa = phi tf^2 / c > KAPPA0, so that its
s_max, lambda and feasibility errors are FACTOR - 1 there and rounding below. The triage must
find KAPPA0 as the edge (docs/design.md §4.6).

Usage: scaled_above.py KAPPA0 FACTOR
"""
import json
import math
import sys

KAPPA0 = float(sys.argv[1])
FACTOR = float(sys.argv[2])


def coefficients(n, tf, phi, c):
    kappa = phi * tf * tf / c
    theta2 = min(math.sqrt(kappa) * ((n - 1.0) / (n - 2.0)) ** (n - 2), kappa / (n - 1.0))
    lambda2 = theta2 / tf ** (n - 1)
    scale = FACTOR if kappa > KAPPA0 else 1.0
    return -(n - 1.0) / (n * tf) * lambda2 * scale, lambda2 * scale


def answer(request):
    if "hello" in request:
        return {"name": "scaled_above.py", "version": "1"}
    l1, l2 = coefficients(int(request["n"]), float(request["tf"]), float(request["phi"]),
                          float(request["c"]))
    return {"id": request["id"], "lambda1": l1, "lambda2": l2}


for line in sys.stdin:
    print(json.dumps(answer(json.loads(line))), flush=True)
