"""arcverify from Python: the suite's own C++ (the compiled ``arcverify._core``), not a copy.

    import arcverify
    arcverify.solve(5, 5, 1, 1)                      # what `arcverify solve --format json` prints
    arcverify.solve(5, 5, 1, 1, methods=["closed_form"])[0]["s_max"]
    arcverify.read_results("runs/r1")                # a DataFrame, one row per result
    arcverify.candidate.serve(my_fn, name="mine")    # a candidate in five lines

Bad input raises ValueError with the message the command line prints after "arcverify: ".
"""
from . import _core
from . import candidate

__all__ = ["solve", "physical_limit", "certified_max", "read_results", "read_summary",
           "history", "candidate"]


def _text(value):
    """An option's value as -o takes it (floats in shortest round-trip digits)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value) if isinstance(value, float) else str(value)


def _assignments(items, what):
    if items is None:
        return []
    if isinstance(items, dict):
        return [f"{key}={_text(value)}" for key, value in items.items()]
    if isinstance(items, str):
        raise TypeError(f"{what}: a list of strings or a dict, not one string")
    return [str(item) for item in items]


def solve(n, tf, phi, c, methods=None, options=None, candidates=None):
    """One case through the chosen methods: the list of results of `arcverify solve --format
    json`, each a dict with exactly its fields and values (the same C++ function computes both).

    methods: None (the command's default, all), a comma-separated string, or a list of names.
    options: method option overrides, {"ipopt.tol": 1e-10} or ["ipopt.tol=1e-10"] (as -o).
    candidates: {"mine": "python3 impl.py"} or ["mine=python3 impl.py"] (as --candidate).
    A candidate is greeted on every call, and its name stays bound to its command for the life of
    the process (another command under the same name is refused, as in a grid file).
    Raises ValueError with the command line's message for bad input.
    """
    if methods is None:
        methods = "all"
    elif not isinstance(methods, str):
        methods = ",".join(methods)
    return _core.solve(n, tf, phi, c, methods, _assignments(options, "options"),
                       _assignments(candidates, "candidates"))


def physical_limit(kappa):
    """s/c of the physical limit (any trajectory at all) for kappa = phi tf^2 / c."""
    return _core.physical_limit(kappa)


def certified_max(n, kappa, theta1, theta2):
    """The certified max over [0, tf] of |a|/phi for the scaled coefficients theta1 = lambda1
    tf^n, theta2 = lambda2 tf^(n-1): (ratio, tau = t/tf where it is reached, error_bound)."""
    return _core.certified_max(n, kappa, theta1, theta2)


def _frame(columns):
    import pandas  # only the readers need it
    return pandas.DataFrame(columns)


def read_results(run_dir):
    """A run's results.jsonl as a DataFrame, one row per result, nested fields flattened
    ("case.n", "case.tf", ...). Read by the suite's one reader: a torn last line (a kill in the
    middle of a write) is left out; any other bad line raises ValueError naming
    results.jsonl:LINE. run_dir may also be the results.jsonl itself."""
    return _frame(_core.result_columns(str(run_dir)))


def read_summary(run_dir):
    """The report's per-method figures (summary.json's "methods") as a DataFrame, one row per
    method in the report's order. run_dir may also be the summary.json itself."""
    return _frame(_core.summary_columns(str(run_dir)))


def history(db):
    """The runs of a history store (arcverify history add / run --history), oldest first, as a
    DataFrame; the libraries' versions as "versions.NAME" columns. The store is only read."""
    return _frame(_core.history_columns(str(db)))
