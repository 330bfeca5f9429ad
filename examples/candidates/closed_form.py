#!/usr/bin/env python3
"""An arcverify candidate in Python: the corrected closed form, served by arcverify.candidate
(the protocol loop: hello, one request a line, a failure of the function costing its case only).

    PYTHONPATH=build/python arcverify run --grid G \\
        --candidate mine="python3 examples/candidates/closed_form.py"

closed_form_raw.py speaks the protocol by hand, for a port to another language.
"""
import arcverify.candidate


def closed_form(n, tf, phi, c):
    kappa = phi * tf * tf / c
    velocity_peak = kappa ** 0.5 * ((n - 1.0) / (n - 2.0)) ** (n - 2)  # eq. (8a), first
    end_deceleration = kappa / (n - 1.0)  # eq. (8a), second, corrected
    theta2 = min(velocity_peak, end_deceleration)
    lambda2 = theta2 / tf ** (n - 1)
    lambda1 = -(n - 1.0) / (n * tf) * lambda2  # eq. (8b)
    return {"lambda1": lambda1, "lambda2": lambda2, "s_max": c * theta2 / n}  # eq. (10)


if __name__ == "__main__":
    arcverify.candidate.serve(closed_form, name="closed_form.py", version="1.0")
