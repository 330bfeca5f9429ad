#!/usr/bin/env python3
"""An arcverify candidate (docs/design.md §6, protocol 1): the paper's formula exactly as printed,
errata included (eqs. (8a), (8b), (10)). Its report shows the flags it earns:

    arcverify run --grid G --candidate printed="python3 examples/candidates/printed_formula.py"
"""
import json
import math
import sys


def printed(n, tf, phi, c):
    root = math.sqrt(phi / c)  # the printed end condition raises phi/c to the 1/2, not 1
    first = root / tf ** (n - 2) * ((n - 1.0) / (n - 2.0)) ** (n - 2)
    second = root * (-1.0 / (n - 1.0)) / tf ** (n - 3)  # printed with a minus sign
    lambda2 = min(first, second)
    lambda1 = -(n - 1.0) / (n * tf) * lambda2
    return lambda1, lambda2, c * tf ** (n - 1) * lambda2 / n


for line in sys.stdin:
    request = json.loads(line)
    if "hello" in request:
        reply = {"name": "printed_formula.py", "version": "as printed"}
    else:
        l1, l2, s_max = printed(int(request["n"]), float(request["tf"]), float(request["phi"]),
                                float(request["c"]))
        reply = {"id": request["id"], "lambda1": l1, "lambda2": l2, "s_max": s_max}
    print(json.dumps(reply), flush=True)
