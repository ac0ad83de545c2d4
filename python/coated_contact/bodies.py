"""The bodies of a contact, mirroring the Rust types ``Elastic``, ``Body`` and ``Pair`` (SI
units). They build the tables of a scene in the pair schema (``[body1]``, ``[body2]``,
``[load]``); a :class:`Pair` is checked by the library when it is made, with messages that
name ``body1.coating.thickness`` and the like."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, Optional

from ._errors import InvalidInputError


def _number(field: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) and not hasattr(value, "__float__"):
        raise InvalidInputError(
            f"invalid {field} = {value!r}: expected a finite number",
            field=field,
            value=repr(value),
            expected="a finite number",
        )
    x = float(value)
    if not math.isfinite(x):
        raise InvalidInputError(
            f"invalid {field} = {x}: expected a finite number",
            field=field,
            value=str(x),
            expected="a finite number",
        )
    return x


@dataclass(frozen=True)
class Elastic:
    """An isotropic elastic material: ``poisson_ratio`` in (-1, 0.5) and exactly one of
    ``youngs_modulus`` (Pa) or ``shear_modulus`` (Pa)."""

    poisson_ratio: float
    youngs_modulus: Optional[float] = None
    shear_modulus: Optional[float] = None

    def to_dict(self) -> Dict[str, float]:
        """The scene keys of the material."""
        d: Dict[str, float] = {}
        if self.youngs_modulus is not None:
            d["youngs_modulus"] = _number("youngs_modulus", self.youngs_modulus)
        if self.shear_modulus is not None:
            d["shear_modulus"] = _number("shear_modulus", self.shear_modulus)
        d["poisson_ratio"] = _number("poisson_ratio", self.poisson_ratio)
        return d


@dataclass(frozen=True)
class Coating:
    """A coating of ``thickness`` (m, >= 0) of ``material``."""

    material: Elastic
    thickness: float

    def to_dict(self) -> Dict[str, float]:
        """The scene keys of the coating (``[bodyN.coating]``)."""
        return {"thickness": _number("thickness", self.thickness), **self.material.to_dict()}


@dataclass(frozen=True)
class Body:
    """One body: a sphere of ``radius`` (m), or a flat (``radius=None``), made of
    ``material`` (None: rigid), optionally with a ``coating`` (on ``material``, or on a rigid
    base when ``material`` is None)."""

    radius: Optional[float] = None
    material: Optional[Elastic] = None
    coating: Optional[Coating] = None

    @classmethod
    def sphere(cls, radius: float, material: Optional[Elastic] = None, coating: Optional[Coating] = None) -> "Body":
        """A sphere of ``radius`` (m)."""
        return cls(radius=radius, material=material, coating=coating)

    @classmethod
    def flat(cls, material: Optional[Elastic] = None, coating: Optional[Coating] = None) -> "Body":
        """A flat body (infinite radius)."""
        return cls(radius=None, material=material, coating=coating)

    def to_dict(self) -> Dict[str, Any]:
        """The scene keys of the body (``[bodyN]``)."""
        d: Dict[str, Any] = {}
        if self.radius is None:
            d["flat"] = True
        else:
            d["radius"] = _number("radius", self.radius)
        if self.material is None:
            d["rigid"] = True
        else:
            d.update(self.material.to_dict())
        if self.coating is not None:
            d["coating"] = self.coating.to_dict()
        return d


@dataclass(frozen=True)
class Pair:
    """The two bodies of a contact; checked when made (at least one curved and one deformable
    body, a coating thinner than its sphere, every value in range)."""

    body1: Body
    body2: Body

    def __post_init__(self) -> None:
        from . import check_scene

        check_scene(self.scene(normal=1.0))

    @classmethod
    def identical_coated_spheres(cls, radius: float, coating: Coating, substrate: Optional[Elastic]) -> "Pair":
        """The paper's case: two identical spheres of ``radius`` (m), each with ``coating`` on
        ``substrate`` (None: a rigid substrate)."""
        body = Body.sphere(radius, substrate, coating)
        return cls(body, body)

    def to_dict(self) -> Dict[str, Any]:
        """The ``[body1]``, ``[body2]`` tables."""
        return {"body1": self.body1.to_dict(), "body2": self.body2.to_dict()}

    def scene(
        self,
        normal: float,
        tangential: Optional[float] = None,
        friction: Optional[float] = None,
        approximation: Optional[str] = None,
        tangential_amplitude: Optional[float] = None,
        *,
        tolerance: Optional[float] = None,
        method: Optional[str] = None,
        **output: bool,
    ) -> Dict[str, Any]:
        """A scene of this pair under ``normal`` load (N), optionally ``tangential`` (N),
        ``friction``, ``approximation`` ("soft" or "stiff"), ``tangential_amplitude`` (N, a
        fretting cycle); ``tolerance``, ``method`` for ``[solver]``; ``output`` flags for
        ``[output]`` (``interface_stresses=True``, ...). Pass it to :func:`solve`."""
        load: Dict[str, Any] = {"normal": normal}
        for k, v in (
            ("tangential", tangential),
            ("friction", friction),
            ("approximation", approximation),
            ("tangential_amplitude", tangential_amplitude),
        ):
            if v is not None:
                load[k] = v
        d: Dict[str, Any] = {**self.to_dict(), "load": load}
        solver = {k: v for k, v in (("tolerance", tolerance), ("method", method)) if v is not None}
        if solver:
            d["solver"] = solver
        if output:
            d["output"] = dict(output)
        return d

    def solve(self, normal: float, **kwargs: Any) -> Dict[str, Any]:
        """:func:`solve` of :meth:`scene` (same arguments)."""
        from . import solve

        return solve(self.scene(normal, **kwargs))
