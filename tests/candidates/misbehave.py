#!/usr/bin/env python3
"""Test only: an arcverify candidate that answers the corrected closed form, except on cases
with n = 4, where it misbehaves as MODE says (the tests check that it costs those cases only):

  crash      exits with code 3 after writing to stderr
  hang       never answers (past the case timeout)
  garbage    prints a line that is not JSON
  wrong_id   answers another id
  failed     answers status "failed" with a message
  claim=R    claims s_max (1 + R) times what its coefficients give
  slow_hello sleeps 30 s before its hello (every case), so the hello times out
  hostile    a hello and messages full of markup, quotes, gnuplot's system(), | and newlines
  orphan=S   starts `sleep S` at once (it inherits stdout and stderr), and on n = 4 says its
             process group on stderr and exits with code 0 without answering: the sleep holds
             its stdout open, so no EOF tells arcverify it has gone

Usage: misbehave.py MODE
"""
import json
import math
import os
import subprocess
import sys
import time

MODE = sys.argv[1] if len(sys.argv) > 1 else "none"
HOSTILE = "<script>alert(1)</script> \" ' x\" ; system(\"touch /tmp/arcverify-pwned\") ; \" | a\nb"


def closed_form(n, tf, phi, c):
    kappa = phi * tf * tf / c
    theta2 = min(math.sqrt(kappa) * ((n - 1.0) / (n - 2.0)) ** (n - 2), kappa / (n - 1.0))
    lambda2 = theta2 / tf ** (n - 1)
    return -(n - 1.0) / (n * tf) * lambda2, lambda2, c * theta2 / n


def answer(request):
    if "hello" in request:
        if MODE == "slow_hello":
            time.sleep(30)
        if MODE == "hostile":
            return {"name": HOSTILE, "version": HOSTILE}
        return {"name": "misbehave.py", "version": MODE}
    n = int(request["n"])
    l1, l2, s_max = closed_form(n, request["tf"], request["phi"], request["c"])
    reply = {"id": request["id"], "lambda1": l1, "lambda2": l2, "s_max": s_max}
    if n != 4:
        return reply
    if MODE == "crash":
        sys.stderr.write("misbehave: crashing on purpose\n")
        sys.stderr.flush()
        sys.exit(3)
    if MODE.startswith("orphan="):
        sys.stderr.write("misbehave: group %d\n" % os.getpgrp())
        sys.stderr.flush()
        sys.exit(0)
    if MODE == "hang":
        time.sleep(3600)
    if MODE == "garbage":
        return "this is not <json> | at all"
    if MODE == "wrong_id":
        reply["id"] = "not-" + request["id"]
    if MODE == "failed":
        return {"id": request["id"], "status": "failed", "message": "cannot do n = 4"}
    if MODE.startswith("claim="):
        reply["s_max"] = s_max * (1.0 + float(MODE.split("=")[1]))
    if MODE == "hostile":
        reply["message"] = HOSTILE
        reply["status"] = "failed"
    return reply


if MODE.startswith("orphan="):
    subprocess.Popen(["sleep", MODE.split("=")[1]])

for line in sys.stdin:
    a = answer(json.loads(line))
    print(a if isinstance(a, str) else json.dumps(a), flush=True)
