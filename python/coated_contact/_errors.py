"""The exceptions of coated_contact.

Every refusal of bad input is an :class:`InvalidInputError`, a subclass of ``ValueError``,
whose message names the field, the value and what is allowed (also as the attributes
``field``, ``value`` and ``expected``); a solve that does not reach its accuracy or fails its
own checks raises :class:`NotConvergedError`, a subclass of ``RuntimeError``.
"""

from __future__ import annotations

from typing import Optional


class InvalidInputError(ValueError):
    """An input outside its valid range.

    Attributes: ``field`` (the parameter or scene key, as spelled by the caller), ``value``
    (the offending value, as text), ``expected`` (what is allowed), ``index`` (the flat index
    of the design in the broadcast inputs, or None).
    """

    def __init__(
        self,
        message: str,
        field: Optional[str] = None,
        value: Optional[str] = None,
        expected: Optional[str] = None,
        index: Optional[int] = None,
    ) -> None:
        super().__init__(message)
        self.field = field
        self.value = value
        self.expected = expected
        self.index = index

    def __reduce__(self):  # picklable across processes (dask)
        return (type(self), (str(self), self.field, self.value, self.expected, self.index))


class TooLargeError(InvalidInputError):
    """A request too large to solve within the memory a solve may use (refused before it
    allocates); ``expected`` says how large it would be and the limit."""


class NotConvergedError(RuntimeError):
    """A solve that did not reach the requested accuracy or failed its own checks.

    Attributes: ``what`` (which computation), ``detail`` (what was reached), ``index``.
    """

    def __init__(
        self,
        message: str,
        what: Optional[str] = None,
        detail: Optional[str] = None,
        index: Optional[int] = None,
    ) -> None:
        super().__init__(message)
        self.what = what
        self.detail = detail
        self.index = index

    def __reduce__(self):
        return (type(self), (str(self), self.what, self.detail, self.index))
