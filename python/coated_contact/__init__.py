"""coated_contact: contact mechanics of coated elastic bodies (two identical coated spheres,
or any pair of bodies), solved in Rust, from Python.

Three levels, the same numbers as the ``coated-contact`` command line:

* dimensionless queries on numpy arrays, broadcast together and solved in parallel with the
  GIL released: :func:`normal` (``C1``, ``C2``, ``C3``), :func:`tangential` (no-slip
  compliance), :func:`slip` (micro-slip at a stick ratio), :func:`fretting` (a load cycle);
  each returns a dict of numpy arrays keyed as the members of ``coefficients --json``;
* scenes in SI units, :func:`solve` (TOML text, a path, a dict or a :class:`Pair` scene),
  returning the dict of ``solve --json``;
* design sweeps, :func:`sweep` (a scene whose values may be ranges or lists), returning the
  table of ``coated-contact sweep`` as a dict of columns; any subset of its designs can be
  solved, so a sweep can be split between processes or machines (:func:`concat_tables`).

Bad input raises :class:`InvalidInputError` (a ``ValueError``) naming the field, the value and
what is allowed; a solve that fails its own checks raises :class:`NotConvergedError` (a
``RuntimeError``). Units: lengths in m, moduli in Pa, loads in N; the dimensionless queries
take ``mu_ratio`` = mu1/mu0 (coating over substrate shear modulus, 0 for a rigid substrate),
Poisson ratios ``nu1`` (coating) and ``nu0`` (substrate) and ``a_over_h`` = a/H (contact
radius over coating thickness).
"""

from __future__ import annotations

import csv as _csv
import io as _io
import json as _json
import os as _os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._errors import InvalidInputError, NotConvergedError, TooLargeError
from .bodies import Body, Coating, Elastic, Pair

__all__ = [
    "normal",
    "tangential",
    "slip",
    "fretting",
    "query",
    "queries",
    "solve",
    "check_scene",
    "sweep",
    "sweep_axes",
    "concat_tables",
    "read_sweep_csv",
    "write_sweep_csv",
    "Elastic",
    "Coating",
    "Body",
    "Pair",
    "InvalidInputError",
    "NotConvergedError",
    "TooLargeError",
    "MAX_DESIGNS",
]

__version__ = "0.1.0"

#: the most designs one call solves (split larger batches, e.g. with dask).
MAX_DESIGNS: int = _native.MAX_ONE_RUN

_ON_ERROR = ("raise", "record")


def queries() -> Dict[str, Dict[str, List[str]]]:
    """The dimensionless queries: for each name its numeric ``inputs`` (broadcast together),
    the ``optional`` ones (may be None), its string ``options`` and its ``outputs`` (keys)."""
    return _native.queries_spec()


def _as_array(name: str, value: Any) -> np.ndarray:
    """``value`` as a float64 array, refusing what is not a real number."""
    try:
        a = np.asarray(value)
    except Exception as e:  # ragged lists and the like
        raise InvalidInputError(
            f"invalid {name} = {_short(value)}: expected a number or an array of numbers ({e})",
            field=name,
            value=_short(value),
            expected="a number or an array of numbers",
        ) from None
    if a.dtype == object or a.dtype.kind not in "iuf":
        raise InvalidInputError(
            f"invalid {name} = {_short(value)}: expected a real number or an array of real "
            f"numbers (got dtype {a.dtype})",
            field=name,
            value=_short(value),
            expected="a real number or an array of real numbers",
        )
    return a.astype(np.float64, copy=False)


def _short(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _broadcast(params: Mapping[str, Any]) -> Tuple[Tuple[int, ...], Dict[str, Optional[np.ndarray]]]:
    """numpy broadcasting of the given parameters (None stays None): the shape and the flat
    contiguous float64 columns."""
    arrays = {k: (None if v is None else _as_array(k, v)) for k, v in params.items()}
    given = {k: a for k, a in arrays.items() if a is not None}
    try:
        shape = np.broadcast_shapes(*(a.shape for a in given.values())) if given else ()
    except ValueError:
        shapes = ", ".join(f"{k} {a.shape}" for k, a in given.items())
        raise InvalidInputError(
            f"invalid shapes {shapes}: expected shapes that broadcast together (numpy rules)",
            field=", ".join(given),
            value=shapes,
            expected="shapes that broadcast together (numpy rules)",
        ) from None
    n = int(np.prod(shape, dtype=np.int64))
    if n > MAX_DESIGNS:
        raise TooLargeError(
            f"the broadcast inputs = {n} designs is too large to solve in one call: at most "
            f"{MAX_DESIGNS} (split them, e.g. with dask)",
            field="the broadcast inputs",
            value=str(n),
            expected=f"at most {MAX_DESIGNS} designs in one call",
        )
    if n == 0:
        raise InvalidInputError(
            f"invalid the broadcast inputs = shape {shape}: expected at least one design",
            field="the broadcast inputs",
            value=str(shape),
            expected="at least one design",
        )
    flat = {
        k: (None if a is None else np.ascontiguousarray(np.broadcast_to(a, shape), dtype=np.float64).ravel())
        for k, a in arrays.items()
    }
    return shape, flat


def _check_choice(name: str, value: Any, allowed: Sequence[str]) -> str:
    if not isinstance(value, str) or value not in allowed:
        expected = " or ".join(f'"{a}"' for a in allowed)
        raise InvalidInputError(
            f"invalid {name} = {_short(value)}: expected {expected}",
            field=name,
            value=_short(value),
            expected=expected,
        )
    return value


def _check_threads(threads: Any) -> Optional[int]:
    if threads is None:
        return None
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or not 1 <= threads <= _native.MAX_THREADS:
        raise InvalidInputError(
            f"invalid threads = {_short(threads)}: expected None (all cores) or a whole number "
            f"from 1 to {_native.MAX_THREADS}",
            field="threads",
            value=_short(threads),
            expected=f"None or a whole number from 1 to {_native.MAX_THREADS}",
        )
    return int(threads)


def _query_timed(
    name: str,
    *,
    threads: Optional[int] = None,
    on_error: str = "raise",
    method: Optional[str] = None,
    approximation: Optional[str] = None,
    **params: Any,
) -> Tuple[Dict[str, np.ndarray], float]:
    """:func:`query`, and the wall time (s) of the parallel solve inside Rust."""
    spec = queries().get(name)
    if spec is None:
        _check_choice("query", name, list(queries()))
    assert spec is not None
    _check_choice("on_error", on_error, _ON_ERROR)
    unknown = sorted(set(params) - set(spec["inputs"]))
    if unknown:
        raise InvalidInputError(
            f"invalid {unknown[0]} = {_short(params[unknown[0]])}: expected one of the inputs of "
            f"{name}: {', '.join(spec['inputs'])}",
            field=unknown[0],
            value=_short(params[unknown[0]]),
            expected=", ".join(spec["inputs"]),
        )
    for k in spec["inputs"]:
        if params.get(k) is None and k not in spec["optional"]:
            raise InvalidInputError(
                f"invalid {k} = None: expected a number or an array of numbers",
                field=k,
                value="None",
                expected="a number or an array of numbers",
            )
    shape, flat = _broadcast({k: params.get(k) for k in spec["inputs"]})
    columns, seconds = _native.query(
        name,
        flat,
        method=method,
        approximation=approximation,
        threads=_check_threads(threads),
        record=on_error == "record",
    )
    out: Dict[str, np.ndarray] = {}
    for k, v in columns.items():
        a = np.asarray(v) if isinstance(v, np.ndarray) else np.array(v, dtype=str)
        out[k] = a.reshape(shape)
    return out, seconds


def query(
    name: str,
    *,
    threads: Optional[int] = None,
    on_error: str = "raise",
    method: Optional[str] = None,
    approximation: Optional[str] = None,
    **params: Any,
) -> Dict[str, np.ndarray]:
    """Any dimensionless query by name (see :func:`queries`): ``query("normal",
    mu_ratio=2, nu1=0.3, nu0=0.28, a_over_h=[0.5, 1, 2], tolerance=1e-8)``. The named
    functions below are this with their defaults."""
    return _query_timed(
        name, threads=threads, on_error=on_error, method=method, approximation=approximation, **params
    )[0]


_ARRAYS = """
    Every numeric argument may be a number or an array; they are broadcast together (numpy
    rules) and every design of the broadcast shape is solved, in parallel on ``threads``
    threads (None: all cores) with the GIL released. Each returned array has the broadcast
    shape. ``on_error="raise"`` (default) raises the error of the first failing design (in
    flat order): :class:`InvalidInputError` for inputs out of range (checked before anything
    is solved), :class:`NotConvergedError` for a solve that fails its checks;
    ``on_error="record"`` adds the key ``error`` (the message, "" where solved) and leaves NaN
    (0 for integers, "" for text) in the outputs of the failed designs only."""


def normal(
    mu_ratio: Any,
    nu1: Any,
    nu0: Any,
    a_over_h: Any,
    tolerance: Any = 1e-8,
    method: str = "nystrom",
    *,
    threads: Optional[int] = None,
    on_error: str = "raise",
) -> Dict[str, np.ndarray]:
    """Frictionless normal contact of two identical coated spheres (the paper's section 2).

    Parameters: ``mu_ratio`` = mu1/mu0 >= 0 (coating over substrate shear modulus; 0 is a
    rigid substrate), ``nu1``, ``nu0`` Poisson ratios in (-1, 0.5) (``nu0`` may be None when
    every ``mu_ratio`` is 0), ``a_over_h`` = a/H >= 0 (contact radius over coating thickness,
    at most 2e4), ``tolerance`` the target relative accuracy in [1e-13, 1e-2], ``method``
    ``"nystrom"`` (dense below a/H = 30, the fast thin-coating solver above) or
    ``"galerkin"`` (Chebyshev-Galerkin).

    Returns the keys of the CLI's ``normal`` member: ``c1`` (approach delta = C1 a^2/R),
    ``c2`` (contact radius a/R = C2 [2(1-nu1)Pz/(pi a^2 mu1)]), ``c3`` (peak pressure over
    Pz/(pi a^2)), ``error_estimate`` (relative), ``peak_location`` (r/a of the peak),
    ``nodes`` (int), ``method``, ``route`` (str; R is the effective radius of the pair, half
    the sphere radius). All dimensionless.
    """
    return query(
        "normal",
        mu_ratio=mu_ratio,
        nu1=nu1,
        nu0=nu0,
        a_over_h=a_over_h,
        tolerance=tolerance,
        method=_check_choice("method", method, ("nystrom", "galerkin")),
        threads=threads,
        on_error=on_error,
    )


def tangential(
    mu_ratio: Any,
    nu1: Any,
    nu0: Any,
    a_over_h: Any,
    tolerance: Any = 1e-8,
    method: str = "nystrom",
    *,
    threads: Optional[int] = None,
    on_error: str = "raise",
) -> Dict[str, np.ndarray]:
    """Tangential loading without slip (the paper's section 3), inputs as :func:`normal`.

    Returns the keys of the CLI's ``tangential`` member: ``compliance`` = C_x mu1 a =
    2 Delta mu1 a / P_x (dimensionless; the paper's Table 3 quantity, Delta the displacement
    of one body), ``error_estimate`` (relative), ``nodes`` (int), ``route`` (str).
    """
    return query(
        "tangential",
        mu_ratio=mu_ratio,
        nu1=nu1,
        nu0=nu0,
        a_over_h=a_over_h,
        tolerance=tolerance,
        method=_check_choice("method", method, ("nystrom", "galerkin")),
        threads=threads,
        on_error=on_error,
    )


def slip(
    mu_ratio: Any,
    nu1: Any,
    nu0: Any,
    a_over_h: Any,
    stick_ratio: Any,
    approximation: str = "soft",
    tolerance: Any = 1e-8,
    *,
    threads: Optional[int] = None,
    on_error: str = "raise",
) -> Dict[str, np.ndarray]:
    """Micro-slip at stick ratio ``stick_ratio`` = c/a in (0, 1) (the paper's section 4; the
    CLI's ``--stick-ratio``), in the ``"soft"`` or ``"stiff"`` approximation; other inputs as
    :func:`normal` (solved by Nystrom to ``tolerance``, at least 1e-12). Designs that differ
    only in the stick ratio share one normal solve.

    Returns the keys of the CLI's ``slip`` member: ``stick_ratio``, ``approximation`` (str),
    ``px_over_f_pz`` = P_x/(f P_z), ``delta_mu1_a_over_px`` = Delta mu1 a / P_x (one body),
    ``center_symmetric_shear`` = (1/2)[tau_zr - tau_ztheta] at r = 0 over P_x/(pi a^2),
    ``delta_over_f`` (0 for soft), ``error_estimate`` (all dimensionless), ``stick_aspect``
    (1: the approximations' stick zone is a circle), ``nodes`` (stick-circle nodes of the
    returned level) and ``route`` (str: the dense or the fast thin-coating solver).
    """
    return query(
        "slip",
        mu_ratio=mu_ratio,
        nu1=nu1,
        nu0=nu0,
        a_over_h=a_over_h,
        stick_ratio=stick_ratio,
        tolerance=tolerance,
        approximation=_check_choice("approximation", approximation, ("soft", "stiff")),
        threads=threads,
        on_error=on_error,
    )


def fretting(
    mu_ratio: Any,
    nu1: Any,
    nu0: Any,
    a_over_h: Any,
    cycle_amplitude: Any,
    approximation: str = "soft",
    tolerance: Any = 1e-8,
    *,
    threads: Optional[int] = None,
    on_error: str = "raise",
) -> Dict[str, np.ndarray]:
    """A fretting cycle of the tangential load between +-Q*, ``cycle_amplitude`` =
    Q*/(f P_z) in (0, 1), at constant normal load (the CLI's ``--cycle-amplitude``); other
    inputs as :func:`slip`.

    Returns the keys of the CLI's ``fretting`` member: ``cycle_amplitude``,
    ``approximation`` (str), ``energy_per_cycle`` = W mu1 a/(f P_z)^2,
    ``displacement_amplitude`` = 2 Delta* mu1 a/(f P_z), ``reversal_stiffness`` and
    ``secant_stiffness`` (over mu1 a), ``stick_ratio`` = c*/a at the peaks,
    ``error_estimate``. All dimensionless.
    """
    return query(
        "fretting",
        mu_ratio=mu_ratio,
        nu1=nu1,
        nu0=nu0,
        a_over_h=a_over_h,
        cycle_amplitude=cycle_amplitude,
        tolerance=tolerance,
        approximation=_check_choice("approximation", approximation, ("soft", "stiff")),
        threads=threads,
        on_error=on_error,
    )


for _f in (normal, tangential, slip, fretting):
    _f.__doc__ = (_f.__doc__ or "") + _ARRAYS


def _text_or_dict(scene: Any, what: str) -> Tuple[Union[str, dict], str]:
    """A scene or sweep as TOML text or a dict, and a stem for its files: TOML text (any
    string with a newline or '='), a path (str or os.PathLike), a dict, or an object with
    ``to_dict()``."""
    if hasattr(scene, "to_dict") and not isinstance(scene, dict):
        scene = scene.to_dict()
    if isinstance(scene, dict):
        return scene, what
    if isinstance(scene, _os.PathLike) or (isinstance(scene, str) and "\n" not in scene and "=" not in scene):
        path = _os.fspath(scene)
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise InvalidInputError(
                f"invalid {what} file = {path}: expected a readable TOML file ({e.strerror})",
                field=f"{what} file",
                value=str(path),
                expected="a readable TOML file",
            ) from None
        stem = _os.path.splitext(_os.path.basename(path))[0] or what
        return text, stem
    if isinstance(scene, str):
        return scene, what
    raise InvalidInputError(
        f"invalid {what} = {_short(scene)}: expected TOML text, a path or a dict",
        field=what,
        value=_short(scene),
        expected="TOML text, a path or a dict",
    )


def solve(scene: Any, out_dir: Optional[Union[str, "_os.PathLike[str]"]] = None) -> Dict[str, Any]:
    """Solves a scene (SI units) as ``coated-contact solve --json`` does.

    ``scene``: TOML text, a path to a TOML file, a dict of the same tables (``{"bodies":
    {"sphere_radius": 0.01}, "coating": {...}, "substrate": {...}, "load": {"normal": 50.0}}``
    or ``body1``/``body2``), or :meth:`Pair.scene`. Stress figures, when the scene asks for
    them, go to ``out_dir`` (default: the working directory).

    Returns the dict of ``solve --json``: ``contact_radius`` (m), ``approach`` (m),
    ``peak_pressure`` (Pa), ``a_over_h``, ``coefficients`` [C1, C2, C3], with a tangential load
    ``tangential_compliance`` (m/N), with friction ``stick_radius`` (m),
    ``tangential_displacement`` (m), ``gross_sliding``, and ``uncoated``, ``error_estimate``,
    ``plan``, ``files``, ``warnings`` (and what the scene adds, e.g. fretting outputs).
    """
    value, stem = _text_or_dict(scene, "scene")
    out = _os.fspath(out_dir) if out_dir is not None else "."
    return _json.loads(_native.solve(value, out, stem))


def check_scene(scene: Any) -> None:
    """Parses and validates a scene without solving it (raises :class:`InvalidInputError`
    naming the key)."""
    value, _ = _text_or_dict(scene, "scene")
    _native.check_scene(value)


def sweep_axes(sweep: Any) -> Tuple[int, List[Tuple[str, list]]]:
    """The designs of a sweep: their number and the swept inputs ``(path, values)`` in product
    order (the last varies fastest; design ``d`` is the row-major index into the product)."""
    value, _ = _text_or_dict(sweep, "sweep")
    return _native.sweep_axes(value)


def sweep(
    sweep: Any,
    designs: Optional[Iterable[int]] = None,
    *,
    threads: Optional[int] = None,
    out_dir: Optional[Union[str, "_os.PathLike[str]"]] = None,
) -> Dict[str, list]:
    """Solves a sweep (a scene whose values may be ranges ``{from, to, steps, spacing}`` or
    lists) as ``coated-contact sweep`` does: every design, or the design numbers ``designs``
    (any subset, e.g. one partition of a cluster job), in parallel with the GIL released.

    Returns the table as a dict of columns (lists, one entry per design, in the order of
    ``designs``): ``design``, each swept input by its dotted scene path (such as
    ``coating.thickness``), the outputs of ``solve --json`` flattened (``coefficients.1`` is C1,
    ``uncoated.contact_radius``, ...; ``plan``, ``files``, ``warnings`` as JSON text) and
    ``error`` (None where solved). A design that fails has None outputs and its message in
    ``error``; it never stops the sweep.
    """
    value, stem = _text_or_dict(sweep, "sweep")
    ds = None
    if designs is not None:
        d = np.asarray(list(designs) if not isinstance(designs, np.ndarray) else designs)
        if d.size and d.dtype.kind not in "iu":
            raise InvalidInputError(
                f"invalid designs = {_short(designs)}: expected whole design numbers",
                field="designs",
                value=_short(designs),
                expected="whole design numbers",
            )
        ds = [int(x) for x in d.ravel()]
    out = _os.fspath(out_dir) if out_dir is not None else "."
    return _native.sweep(value, ds, _check_threads(threads), out, stem)


def concat_tables(tables: Iterable[Mapping[str, Sequence[Any]]]) -> Dict[str, list]:
    """Joins sweep tables of parts of one sweep (each from :func:`sweep` with some
    ``designs``) into one, rows in design order. Columns come in the order of first appearance
    with ``error`` last, as :func:`sweep` orders them: the joined table equals the table of the
    whole sweep when every part holds consecutive designs (e.g. ``numpy.array_split`` of the
    design numbers)."""
    tables = [t for t in tables if len(t.get("design", [])) > 0]
    tables.sort(key=lambda t: min(t["design"]))
    columns: List[str] = []
    for t in tables:
        for k in t:
            if k != "error" and k not in columns:
                columns.append(k)
    columns.append("error")
    rows = []
    for t in tables:
        n = len(t["design"])
        for i in range(n):
            rows.append([t[k][i] if k in t else None for k in columns])
    rows.sort(key=lambda r: r[0])
    return {k: [r[j] for r in rows] for j, k in enumerate(columns)}


def _cell(text: str) -> Any:
    if text == "":
        return None
    if text in ("true", "false"):
        return text == "true"
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text


def read_sweep_csv(path_or_text: Union[str, "_os.PathLike[str]"]) -> Dict[str, list]:
    """Reads a CSV written by ``coated-contact sweep`` (a path, or the CSV text itself) into
    the dict of columns :func:`sweep` returns: empty cells as None, ``true``/``false`` as
    booleans, numbers as int or float (read back exactly), other cells as text."""
    if isinstance(path_or_text, str) and "\n" in path_or_text:
        text = path_or_text
    else:
        with open(_os.fspath(path_or_text), encoding="utf-8", newline="") as f:
            text = f.read()
    reader = _csv.reader(_io.StringIO(text))
    header = next(reader)
    cols: Dict[str, list] = {k: [] for k in header}
    for row in reader:
        for k, v in zip(header, row):
            cols[k].append(_cell(v))
    return cols


def _number_text(x: float) -> str:
    """``x`` as ``coated-contact sweep`` writes it (Rust's shortest round-trip text): plain
    from 1e-4 up to 1e16 (``23``, ``0.000115``), else ``d.ddde-6``."""
    import decimal

    if x == 0.0:
        return "-0" if str(x).startswith("-") else "0"
    d = decimal.Decimal(repr(x))
    if 1e-4 <= abs(x) < 1e16:
        t = format(d, "f")
        if "." in t:
            t = t.rstrip("0").rstrip(".")
        return t
    sign, digits, exp = d.as_tuple()
    ds = "".join(map(str, digits)).rstrip("0") or "0"
    e = d.adjusted()
    mant = ds[0] + ("." + ds[1:] if len(ds) > 1 else "")
    return ("-" if sign else "") + f"{mant}e{e}"


def _cell_text(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return _number_text(v)
    return str(v)


def write_sweep_csv(table: Mapping[str, Sequence[Any]], path: Union[str, "_os.PathLike[str]"]) -> None:
    """Writes a table of :func:`sweep` (or :func:`concat_tables`) as the CSV ``coated-contact
    sweep`` writes, byte for byte: the whole file is written beside ``path`` and then renamed,
    so no partial file is ever left under that name."""
    cols = list(table)
    path = _os.fspath(path)
    tmp = f"{path}.partial-{_os.getpid()}"
    try:
        with open(tmp, "w", newline="", encoding="utf-8") as f:
            w = _csv.writer(f, lineterminator="\n")
            w.writerow(cols)
            for i in range(len(table[cols[0]]) if cols else 0):
                w.writerow([_cell_text(table[c][i]) for c in cols])
        _os.replace(tmp, path)
    finally:
        if _os.path.exists(tmp):
            _os.remove(tmp)
