"""arcverify.solve against the command line: the same fields and the same numbers, bit for bit,
and the same refusals with the same messages."""
import json
import math
import random

import pytest

import arcverify
from conftest import run_cli

# Every field but the method's time, which no two runs share.
TIMED = {"wall_time_s"}


def cli_results(n, tf, phi, c, methods=None):
    args = ["solve", "--n", repr(n), "--tf", repr(tf), "--phi", repr(phi), "--c", repr(c),
            "--format", "json"]
    if methods is not None:
        args += ["--method", ",".join(methods)]
    return json.loads(run_cli(*args)[1])["results"]


def same_bits(a, b):
    """Equal as the contract's values: floats bit for bit (NaN never appears: null)."""
    if isinstance(a, float) or isinstance(b, float):
        return type(a) is type(b) and (a == b and math.copysign(1, a) == math.copysign(1, b))
    if isinstance(a, dict):
        return list(a) == list(b) and all(same_bits(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(same_bits(x, y) for x, y in zip(a, b))
    return type(a) is type(b) and a == b


def assert_same(python, cli):
    assert [r["method"] for r in python] == [r["method"] for r in cli]
    for p, c in zip(python, cli):
        assert list(p) == list(c), p["method"]  # the same fields, in the same order
        for key in p:
            if key not in TIMED:
                assert same_bits(p[key], c[key]), (p["method"], key, p[key], c[key])
        assert isinstance(p["wall_time_s"], float)


def random_cases(count, seed):
    rng = random.Random(seed)
    for _ in range(count):
        n = rng.randint(3, 30)
        tf = 10 ** rng.uniform(-1, 2)
        phi = 10 ** rng.uniform(-2, 2)
        c = 10 ** rng.uniform(-1, 3)
        yield n, tf, phi, c


FAST = ["closed_form", "paper_printed", "certified", "physical_limit"]


@pytest.mark.parametrize("case", list(random_cases(12, seed=27)))
def test_fast_methods_bit_identical_to_the_cli(case):
    assert_same(arcverify.solve(*case, methods=FAST), cli_results(*case, methods=FAST))


@pytest.mark.parametrize("case", list(random_cases(2, seed=2027)))
def test_default_methods_are_the_clis_and_bit_identical(case):
    assert_same(arcverify.solve(*case), cli_results(*case))


def test_methods_as_a_string_or_a_list_and_options_as_a_dict_or_a_list():
    by_list = arcverify.solve(5, 5, 1, 1, methods=["closed_form", "certified"])
    by_text = arcverify.solve(5, 5, 1, 1, methods="closed_form,certified")
    assert [r["s_max"] for r in by_list] == [r["s_max"] for r in by_text]
    as_dict = arcverify.solve(5, 5, 1, 1, methods=["ipopt"], options={"ipopt.tol": 1e-10})
    as_list = arcverify.solve(5, 5, 1, 1, methods=["ipopt"], options=["ipopt.tol=1e-10"])
    assert as_dict[0]["options"] == as_list[0]["options"]
    assert as_dict[0]["options"]["tol"] == 1e-10


# (what, CLI arguments after solve, solve's keyword arguments): every refusal of solve.
REFUSALS = [
    ("degree", ["--n", "2"], {"n": 2}),
    ("degree fraction", ["--n", "3.5"], {"n": 3.5}),
    ("negative tf", ["--tf", "-1"], {"tf": -1.0}),
    ("nan phi", ["--phi", "nan"], {"phi": math.nan}),
    ("infinite c", ["--c", "inf"], {"c": math.inf}),
    ("zero c", ["--c", "0"], {"c": 0.0}),
    ("kappa too large", ["--tf", "1e80", "--phi", "1e10"], {"tf": 1e80, "phi": 1e10}),
    ("unknown method", ["--method", "nope"], {"methods": ["nope"]}),
    ("unknown nlopt algorithm", ["--method", "nlopt:FOO"], {"methods": ["nlopt:FOO"]}),
    ("option without =", ["-o", "ipopt"], {"options": ["ipopt"]}),
    ("option of an unknown method", ["-o", "nope.tol=1"], {"options": {"nope.tol": 1}}),
    ("unknown key", ["-o", "ipopt.toll=1"], {"options": {"ipopt.toll": 1}}),
    ("key of another type", ["-o", "ipopt.max_iter=abc"], {"options": {"ipopt.max_iter": "abc"}}),
    ("value out of range", ["-o", "ipopt.tol=-1"], {"options": {"ipopt.tol": -1}}),
    ("value not allowed", ["-o", "ipopt.mu_strategy=fast"], {"options": ["ipopt.mu_strategy=fast"]}),
    ("algorithm the method cannot run", ["-o", "nlopt_slsqp.algorithm=LD_MMA"],
     {"options": ["nlopt_slsqp.algorithm=LD_MMA"]}),
    ("samples", ["-o", "certified.samples=0"], {"options": ["certified.samples=0"]}),
    ("candidate name", ["--candidate", "no/slash=python3 x.py"],
     {"candidates": ["no/slash=python3 x.py"]}),
    ("candidate without command", ["--candidate", "mine="], {"candidates": ["mine="]}),
    ("candidate that cannot start", ["--candidate", "mine=/nonexistent/candidate"],
     {"candidates": {"mine": "/nonexistent/candidate"}}),
]


@pytest.mark.parametrize("what,args,kwargs", REFUSALS, ids=[r[0] for r in REFUSALS])
def test_every_refusal_is_a_value_error_with_the_clis_message(what, args, kwargs):
    base = {"--n": "5", "--tf": "5", "--phi": "1", "--c": "1"}
    cli_args = []
    for flag, value in base.items():
        if flag not in args:
            cli_args += [flag, value]
    code, out, err = run_cli("solve", *cli_args, *args, "--format", "json", check=False)
    assert code == 2 and out == "", what
    assert err.startswith("arcverify: ") and err.count("\n") == 1, err
    call = {"n": 5, "tf": 5.0, "phi": 1.0, "c": 1.0, **kwargs}
    with pytest.raises(ValueError) as raised:
        arcverify.solve(**call)
    assert str(raised.value) == err[len("arcverify: "):-1]


def test_physical_limit_is_the_methods_s_over_c():
    # physical_limit's s_max for c = 2 m is c times the limit of kappa = phi tf^2 / c.
    result = arcverify.solve(5, 3.0, 2.0, 2.0, methods=["physical_limit"])[0]
    assert arcverify.physical_limit(2.0 * 9.0 / 2.0) * 2.0 == result["s_max"]
    # Past the switch kappa >= varpi^2 the limit is sqrt(kappa) + pi/2 - varpi exactly.
    varpi = 2.62205755429211981046
    assert arcverify.physical_limit(100.0) == pytest.approx(10 + math.pi / 2 - varpi, rel=1e-15)
    with pytest.raises(ValueError, match="kappa"):
        arcverify.physical_limit(0.0)


def test_certified_max_of_the_closed_form_is_one():
    # The corrected closed form touches |a| = phi: its certified max |a|/phi is 1 within the
    # bound it states (and the worst violation of docs/evidence.md's random family).
    n, kappa = 5, 25.0
    theta2 = min(math.sqrt(kappa) * ((n - 1) / (n - 2)) ** (n - 2), kappa / (n - 1))
    theta1 = -(n - 1) / n * theta2
    ratio, tau, error_bound = arcverify.certified_max(n, kappa, theta1, theta2)
    assert abs(ratio - 1) <= 1e-13
    assert 0 <= tau <= 1 and 0 <= error_bound < 1e-12
    with pytest.raises(ValueError, match="n must be an integer"):
        arcverify.certified_max(2, kappa, theta1, theta2)
