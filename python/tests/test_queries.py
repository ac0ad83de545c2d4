"""The dimensionless queries against the CLI's ``coefficients --json`` for the same inputs
(the same Rust functions answer both, so the numbers must be equal to the last bit), numpy
broadcasting, and refusals."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

import coated_contact as cc

# (mu_ratio, nu1, nu0, a_over_h): soft and stiff coatings, a rigid substrate, the fast route
CASES = [
    (2.0, 0.3, 0.28, 0.5),
    (0.1, 0.25, 0.3, 3.0),
    (10.0, 0.2, 0.3, 1.0),
    (0.0, 0.3, None, 2.0),
    (4.0, 0.25, 0.3, 40.0),
]


def _args(mu, nu1, nu0, a):
    args = ["coefficients", "--mu-ratio", repr(mu), "--nu1", repr(nu1), "--a-over-h", repr(a)]
    if nu0 is not None:
        args += ["--nu0", repr(nu0)]
    return args


@pytest.mark.parametrize("method", ["nystrom", "galerkin"])
def test_normal_and_tangential_equal_the_cli(cli, method):
    for mu, nu1, nu0, a in CASES:
        if method == "galerkin" and a > 10:
            continue  # the CLI runs Galerkin dense only; keep the test quick
        j = cli.json(_args(mu, nu1, nu0, a) + ["--tangential", "--method", method])
        n = cc.normal(mu, nu1, nu0, a, method=method)
        t = cc.tangential(mu, nu1, nu0, a, method=method)
        for k in ("c1", "c2", "c3", "error_estimate", "peak_location", "nodes"):
            assert n[k].shape == ()
            assert n[k] == j["normal"][k], (mu, nu1, nu0, a, k)
        assert str(n["route"]) == j["normal"]["route"]
        assert str(n["method"]) == method
        for k in ("compliance", "error_estimate", "nodes"):
            assert t[k] == j["tangential"][k], (mu, nu1, nu0, a, k)


@pytest.mark.parametrize("approx", ["soft", "stiff"])
def test_slip_equals_the_cli_stick_ratio(cli, approx):
    ratios = np.array([0.2, 0.5, 0.8])
    s = cc.slip(2.0, 0.3, 0.28, 1.5, ratios, approximation=approx)
    assert s["px_over_f_pz"].shape == (3,)
    for i, c in enumerate(ratios):
        j = cli.json(_args(2.0, 0.3, 0.28, 1.5) + ["--stick-ratio", repr(float(c)), "--approx", approx])
        for k in ("stick_ratio", "stick_aspect", "px_over_f_pz", "delta_mu1_a_over_px",
                  "center_symmetric_shear", "delta_over_f", "error_estimate", "nodes"):
            assert s[k][i] == j["slip"][k], (c, k)
        for k in ("approximation", "route"):
            assert str(s[k][i]) == j["slip"][k], (c, k)


def test_arrays_broadcast_and_each_design_is_its_scalar_call():
    mu = np.array([0.5, 2.0, 8.0])[:, None]
    a = np.array([0.25, 1.0, 4.0, 12.0])[None, :]
    r = cc.normal(mu, 0.3, 0.28, a, tolerance=1e-9)
    assert r["c1"].shape == (3, 4) and r["nodes"].dtype.kind == "i"
    for i in range(3):
        for k in range(4):
            one = cc.normal(float(mu[i, 0]), 0.3, 0.28, float(a[0, k]), tolerance=1e-9)
            assert r["c2"][i, k] == one["c2"] and r["c3"][i, k] == one["c3"]
    # threads do not change a digit
    r1 = cc.normal(mu, 0.3, 0.28, a, tolerance=1e-9, threads=1)
    assert np.array_equal(r1["c1"], r["c1"]) and np.array_equal(r1["c3"], r["c3"])
    assert np.all(np.isfinite(r["c1"])) and np.all(r["error_estimate"] < 1e-8)


def test_a_homogeneous_body_is_hertz():
    # mu_ratio 1, nu1 = nu0: the body is homogeneous; Hertz (delta = a^2/R, a^3 = 3 P R (1-nu)
    # / (4 mu) for the pair) gives C1 = 1, C2 = 3 pi / 8, C3 = 3/2; the requested tolerance
    # 1e-10 bounds the difference
    r = cc.normal(1.0, [0.2, 0.3, 0.45], [0.2, 0.3, 0.45], [0.3, 1.0, 5.0], tolerance=1e-10)
    assert np.allclose(r["c1"], 1.0, rtol=1e-9, atol=0)
    assert np.allclose(r["c2"], 3 * np.pi / 8, rtol=1e-9, atol=0)
    assert np.allclose(r["c3"], 1.5, rtol=1e-9, atol=0)


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(mu_ratio=-1.0), "mu_ratio"),
        (dict(mu_ratio=2e6), "mu_ratio"),
        (dict(mu_ratio=float("nan")), "mu_ratio"),
        (dict(nu1=0.5), "nu1"),
        (dict(nu1=float("inf")), "nu1"),
        (dict(nu0=-1.0), "nu0"),
        (dict(nu0=None), "nu0"),
        (dict(a_over_h=-0.1), "a_over_h"),
        (dict(a_over_h=float("nan")), "a_over_h"),
        (dict(tolerance=0.0), "tolerance"),
        (dict(tolerance=0.5), "tolerance"),
        (dict(method="fem"), "method"),
        (dict(a_over_h="one"), "a_over_h"),
        (dict(a_over_h=[1.0, [2.0]]), "a_over_h"),
        (dict(a_over_h=np.array([1.0, 2.0]), nu1=np.array([0.2, 0.3, 0.4])), None),
        (dict(a_over_h=np.array([])), None),
        (dict(a_over_h=None), "a_over_h"),
    ],
)
def test_bad_input_is_a_value_error_naming_field_value_and_range(kwargs, field):
    base = dict(mu_ratio=2.0, nu1=0.3, nu0=0.28, a_over_h=1.0)
    base.update(kwargs)
    with pytest.raises(ValueError) as e:
        cc.normal(**base)
    assert isinstance(e.value, cc.InvalidInputError)
    if field is not None:
        assert e.value.field == field
        assert field in str(e.value) and e.value.expected and e.value.expected in str(e.value)


def test_a_bad_design_in_an_array_is_named_with_its_index():
    with pytest.raises(ValueError) as e:
        cc.normal(2.0, [0.3, 0.3, 0.7], 0.28, 1.0)
    assert e.value.index == 2 and "0.7" in str(e.value) and "design 2 of 3" in str(e.value)
    r = cc.normal(2.0, [0.3, 0.3, 0.7], 0.28, 1.0, on_error="record")
    assert list(r["error"][:2]) == ["", ""] and "nu1" in r["error"][2]
    assert np.isnan(r["c1"][2]) and np.isfinite(r["c1"][:2]).all()


def test_not_converged_error_is_a_runtime_error_and_pickles():
    import pickle

    assert issubclass(cc.NotConvergedError, RuntimeError)
    e = pickle.loads(pickle.dumps(cc.NotConvergedError("x", what="normal", detail="d", index=3)))
    assert (e.what, e.detail, e.index, str(e)) == ("normal", "d", 3, "x")
    e = pickle.loads(pickle.dumps(cc.InvalidInputError("m", field="nu1", value="0.7", expected="r")))
    assert (e.field, e.value, e.expected) == ("nu1", "0.7", "r")


def test_the_gil_is_released_while_solving():
    # another Python thread keeps counting while Rust solves: with the GIL held it could not
    counts = []
    stop = threading.Event()

    def count():
        n = 0
        while not stop.is_set():
            n += 1
            time.sleep(0.001)
        counts.append(n)

    a = np.linspace(0.5, 20.0, 400)
    t = threading.Thread(target=count)
    t.start()
    start = time.perf_counter()
    cc.tangential(np.linspace(0.5, 8.0, 400)[:, None], 0.3, 0.28, a[None, :4], tolerance=1e-10)
    elapsed = time.perf_counter() - start
    stop.set()
    t.join()
    # at least a tenth of the ticks a free thread would make in that time
    assert counts[0] > 0.1 * elapsed / 0.0011, (counts, elapsed)
