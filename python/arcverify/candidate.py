"""A candidate (docs/design.md §6, protocol 1) from a Python function:

    import arcverify.candidate

    def mine(n, tf, phi, c):
        ...
        return lambda1, lambda2

    arcverify.candidate.serve(mine, name="mine", version="1.0")

Then: arcverify run --grid G --candidate mine="python3 mine.py". fn may return (lambda1,
lambda2) or a dict with "lambda1", "lambda2" and the optional "s_max" (its claim), "status"
("ok" or "failed") and "message". An exception in fn answers its case with status "failed" and
the exception and its traceback as the message; the next case is served as usual.
"""
import json
import sys
import traceback

__all__ = ["serve", "answer"]


def _response(fn, request):
    value = fn(int(request["n"]), float(request["tf"]), float(request["phi"]),
               float(request["c"]))
    if isinstance(value, dict):
        response = dict(value)
    else:
        lambda1, lambda2 = value
        response = {"lambda1": lambda1, "lambda2": lambda2}
    response["id"] = request["id"]
    return response


def answer(fn, request, name="python", version="0"):
    """The response line (JSON text, no newline) to one request of the protocol."""
    try:
        if not isinstance(request, dict):
            raise ValueError(f"not a request: {request!r}")
        if "hello" in request:
            return json.dumps({"name": name, "version": version})
        return json.dumps(_response(fn, request), allow_nan=False)
    except Exception as error:  # pylint: disable=broad-except: fn's failure is its case's answer
        case_id = request.get("id", "") if isinstance(request, dict) else ""
        # The exception first: arcverify keeps the first 200 characters of a message.
        what = "".join(traceback.format_exception_only(type(error), error)).strip()
        return json.dumps({"id": case_id, "status": "failed",
                           "message": what + "\n" + traceback.format_exc()})


def serve(fn, name="python", version="0", stdin=None, stdout=None):
    """Answers requests, one JSON object a line, until EOF on stdin."""
    stdin = sys.stdin if stdin is None else stdin
    stdout = sys.stdout if stdout is None else stdout
    for line in stdin:
        try:
            request = json.loads(line)
        except ValueError as error:
            request = error
        stdout.write(answer(fn, request, name, version) + "\n")
        stdout.flush()
