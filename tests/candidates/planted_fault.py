#!/usr/bin/env python3
"""Planted faults for the hunt's tests (docs/design.md §4.10): the closed form of
examples/candidates/closed_form_raw.py, wrong in one small place of the default box.

    planted_fault.py bump     lambda2 * (1 + 1e-6 / (1 + ((ln kappa - ln 193) / 5e-5)^2)) at n = 5:
                              a Lorentzian of peak 1e-6 relative, above the closed form's
                              tolerance (1e-12) only within 5e-5 * sqrt(1e6 - 1) ~ 0.05 of
                              ln 193 (a width of 0.1 in ln kappa, between the default grid's
                              points); its tail is below the tolerance but above rounding for
                              about 1.5 either side, which a search can climb
    planted_fault.py corner   "failed" where n = 12, kappa > 1e5 and t_f > 7 s: one corner only
    planted_fault.py switch   lambda2 * (1 + 1e-9) at n = 7 within 1e-6 relative of its switch
"""
import json
import math
import sys

MODE = sys.argv[1] if len(sys.argv) > 1 else "bump"


def switch_kappa(n):
    return ((n - 1.0) * ((n - 1.0) / (n - 2.0)) ** (n - 2)) ** 2


def fault(n, tf, kappa):
    """The relative error planted in lambda2, or None where the candidate fails."""
    if MODE == "bump" and n == 5:
        return 1e-6 / (1.0 + ((math.log(kappa) - math.log(193.0)) / 5e-5) ** 2)
    if MODE == "corner" and n == 12 and kappa > 1e5 and tf > 7.0:
        return None
    if MODE == "switch" and n == 7 and abs(kappa / switch_kappa(7) - 1.0) <= 1e-6:
        return 1e-9
    return 0.0


def answer(request):
    if "hello" in request:
        return {"name": "planted_fault.py", "version": "1.0"}
    n, tf, phi, c = (int(request["n"]), float(request["tf"]), float(request["phi"]),
                     float(request["c"]))
    kappa = phi * tf * tf / c
    velocity_peak = math.sqrt(kappa) * ((n - 1.0) / (n - 2.0)) ** (n - 2)  # eq. (8a), first
    end_deceleration = kappa / (n - 1.0)  # eq. (8a), second, corrected
    error = fault(n, tf, kappa)
    if error is None:
        return {"id": request["id"], "status": "failed", "message": "planted: this corner"}
    theta2 = min(velocity_peak, end_deceleration) * (1.0 + error)
    lambda2 = theta2 / tf ** (n - 1)
    lambda1 = -(n - 1.0) / (n * tf) * lambda2  # eq. (8b): at rest at t_f
    return {"id": request["id"], "lambda1": lambda1, "lambda2": lambda2}


for line in sys.stdin:
    print(json.dumps(answer(json.loads(line))), flush=True)
