#!/usr/bin/env python3
"""An arcverify candidate (docs/design.md §6, protocol 1): the corrected closed form, standard library only.

    arcverify run --grid G --candidate mine="python3 examples/candidates/closed_form_raw.py"

The protocol by hand, for a port to another language: one JSON object a line on stdin, one
answer a line on stdout, flushed; EOF: exit. In Python, closed_form.py does the same through
arcverify.candidate.serve.
"""
import json
import math
import sys


def closed_form(n, tf, phi, c):
    kappa = phi * tf * tf / c
    velocity_peak = math.sqrt(kappa) * ((n - 1.0) / (n - 2.0)) ** (n - 2)  # eq. (8a), first
    end_deceleration = kappa / (n - 1.0)  # eq. (8a), second, corrected
    theta2 = min(velocity_peak, end_deceleration)
    lambda2 = theta2 / tf ** (n - 1)
    lambda1 = -(n - 1.0) / (n * tf) * lambda2  # eq. (8b)
    return lambda1, lambda2, c * theta2 / n  # eq. (10)


def answer(request):
    if "hello" in request:
        return {"name": "closed_form_raw.py", "version": "1.0"}
    try:
        l1, l2, s_max = closed_form(int(request["n"]), float(request["tf"]),
                                    float(request["phi"]), float(request["c"]))
        return {"id": request["id"], "lambda1": l1, "lambda2": l2, "s_max": s_max}
    except (KeyError, ValueError, ZeroDivisionError) as e:
        return {"id": request.get("id", ""), "status": "failed", "message": str(e)}


for line in sys.stdin:
    print(json.dumps(answer(json.loads(line))), flush=True)
