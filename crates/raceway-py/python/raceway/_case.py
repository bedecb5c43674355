"""Cases and results: :class:`Case` (a validated case file) and :class:`Result` (its report)."""

from __future__ import annotations

import json
import os
from typing import TYPE_CHECKING, Any, Dict, List, Mapping, Optional, Union

from . import _native
from ._errors import NotConverged

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np
    import pandas as pd

__all__ = ["Case", "Result", "paper_case"]


def _json_default(value: Any) -> Any:
    # numpy scalars and arrays in a case dict
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"{type(value).__name__} is not a case value")


class Case:
    """A validated Raceway case (the TOML case file of ``raceway run``).

    Build one with :meth:`from_toml` or :meth:`from_dict`; vary it with :meth:`with_values`;
    solve it with :meth:`solve`. A case is immutable, and pickles as its TOML text (so it can
    travel to Dask workers on other machines).
    """

    __slots__ = ("_native",)

    def __init__(self, native: "_native.NativeCase") -> None:
        self._native = native

    @classmethod
    def from_toml(
        cls, source: Union[str, "os.PathLike[str]"], *, name: Optional[str] = None
    ) -> "Case":
        """A case from a TOML file path or from TOML text.

        A ``str`` holding a newline or ``=`` is read as TOML text; any other ``str`` (or an
        ``os.PathLike``) is a path, read with lubricant files relative to its folder.
        ``name`` is used when the case has no ``name`` key.

        Raises :class:`raceway.CaseError` (with ``key``, ``line``, ``allowed``) for an unusable
        case and ``OSError`` for a file that cannot be read.
        """
        if isinstance(source, os.PathLike) or (
            isinstance(source, str) and "\n" not in source and "=" not in source
        ):
            path = os.fspath(source)
            native = _native.NativeCase.read(path)
            if name is not None and native.name != name:
                native = _native.NativeCase.from_text(
                    native.text, native.origin, name, native.directory
                )
            return cls(native)
        if not isinstance(source, str):
            raise TypeError("from_toml takes a path or TOML text")
        return cls(_native.NativeCase.from_text(source, "<string>", name, None))

    @classmethod
    def from_dict(
        cls,
        document: Mapping[str, Any],
        *,
        name: Optional[str] = None,
        directory: Optional[Union[str, "os.PathLike[str]"]] = None,
    ) -> "Case":
        """A case from a dict shaped like the TOML file (``{"geometry": {...}, ...}``).

        ``directory`` is the folder lubricant ``file`` entries are relative to.
        """
        if not isinstance(document, Mapping):
            raise TypeError("from_dict takes a dict of the case file's tables")
        text = json.dumps(document, default=_json_default)
        folder = os.fspath(directory) if directory is not None else None
        return cls(_native.NativeCase.from_json(text, "<dict>", name, folder))

    @classmethod
    def _from_text(
        cls,
        text: str,
        origin: str,
        name: Optional[str],
        directory: Optional[str],
    ) -> "Case":
        return cls(_native.NativeCase.from_text(text, origin, name, directory))

    def __reduce__(self) -> Any:
        d = self._native.directory
        return (
            Case._from_text,
            (self.toml, self.origin, self._native.default_name, None if d is None else str(d)),
        )

    def with_values(self, values: Mapping[str, Any]) -> "Case":
        """A new case with dotted keys set: ``case.with_values({"loads.axial_n": 5000.0})``.

        Values are numbers, bools or strings (``{"model.analysis": "quasi-static"}``); a key
        that is absent is added (with its table). The new case is validated.
        """
        if not isinstance(values, Mapping):
            raise TypeError("with_values takes a dict of dotted keys and values")
        return Case(self._native.with_values([(str(k), v) for k, v in values.items()]))

    def solve(self, *, strict: bool = True) -> "Result":
        """Solves the case (the GIL is released while it runs, so threads solve in parallel).

        With ``strict`` (the default) a solve that does not converge, or a bearing that cannot
        carry the load, raises :class:`raceway.NotConverged` with the partial result attached
        as ``.result``; with ``strict=False`` that result is returned (``converged`` false).
        """
        report = self._native.solve()
        result = Result(report.json(False), report.json(True))
        if strict and not result.converged:
            d = result.to_dict()
            k = d.get("kinematics") or {}
            if k and not k.get("converged") and k.get("termination") == d.get("termination"):
                # The quasi-static state converged, the kinematics did not: their count.
                n, change = k.get("coupling_iterations"), k.get("coupling_change")
                counted = f"{n} completed coupling iteration{'' if n == 1 else 's'}"
                if change is not None:
                    # As the CLI prints it (Rust's {:.3e}: no sign or padding in the exponent).
                    mantissa, exponent = f"{change:.3e}".split("e")
                    counted += f", coupling change {mantissa}e{int(exponent)}"
            else:
                counted = (
                    f"{d.get('iterations')} iterations, residual {d.get('residual_n')} N"
                )
            raise NotConverged(
                f"{self.name}: not converged ({d.get('termination')}) after {counted}: "
                f"{d.get('message')}",
                result,
            )
        return result

    def to_dict(self) -> Dict[str, Any]:
        """The case as a dict of its TOML tables (``Case.from_dict`` takes it back)."""
        return json.loads(self._native.to_json())

    @property
    def toml(self) -> str:
        """The case's TOML text (what is shipped to Dask workers)."""
        return self._native.text

    @property
    def name(self) -> str:
        """The case name (its ``name`` key, else the file stem)."""
        return self._native.name

    @property
    def origin(self) -> str:
        """Where the case came from (a path, ``"<string>"``, ``"<dict>"``, ``"... with k = v"``)."""
        return self._native.origin

    @property
    def analysis(self) -> str:
        """``"quasi-static"`` or ``"quasi-dynamic"``."""
        return self._native.analysis

    def __repr__(self) -> str:
        return f"Case(name={self.name!r}, analysis={self.analysis!r}, origin={self.origin!r})"


class Result:
    """The result of one solve: the document of ``raceway run --json``.

    ``to_dict()`` is that document; the attributes are views of it. A result pickles as its
    JSON text.
    """

    __slots__ = ("_json", "_pretty", "_dict")

    def __init__(self, json_text: str, pretty: Optional[str] = None) -> None:
        self._json = json_text
        self._pretty = pretty
        self._dict: Optional[Dict[str, Any]] = None

    def __reduce__(self) -> Any:
        return (Result, (self._json, self._pretty))

    def to_dict(self) -> Dict[str, Any]:
        """The whole report as a dict (a fresh copy each call): the document of
        ``raceway run --json``."""
        return json.loads(self._json)

    def _doc(self) -> Dict[str, Any]:
        if self._dict is None:
            self._dict = json.loads(self._json)
        return self._dict

    def to_json(self, *, pretty: bool = False) -> str:
        """The report as JSON text; ``pretty=True`` gives exactly what ``raceway run --json``
        prints (without its final newline)."""
        if pretty:
            if self._pretty is None:
                # Same layout as serde_json's pretty printer for this document.
                return json.dumps(self._doc(), indent=2, ensure_ascii=False)
            return self._pretty
        return self._json

    @property
    def converged(self) -> bool:
        """Whether the solve converged and the solution is admissible."""
        return bool(self._doc()["converged"])

    @property
    def name(self) -> str:
        """The case name."""
        return self._doc()["name"]

    @property
    def termination(self) -> str:
        """Why the solver stopped (``"converged"``, ``"max-iterations"``, ...)."""
        return self._doc()["termination"]

    @property
    def message(self) -> str:
        """The explanation when not converged (empty otherwise)."""
        return self._doc()["message"]

    @property
    def iterations(self) -> int:
        """Newton iterations."""
        return self._doc()["iterations"]

    @property
    def residual_n(self) -> float:
        """Largest force residual [N]."""
        return self._doc()["residual_n"]

    @property
    def ring_displacement(self) -> Dict[str, float]:
        """Inner-ring displacement ``{axial_um, radial_y_um, radial_z_um, tilt_y_mrad, tilt_z_mrad}``."""
        return dict(self._doc()["ring_displacement"])

    @property
    def kinematics(self) -> Optional[Dict[str, Any]]:
        """The quasi-dynamic kinematics (``None`` for a quasi-static analysis)."""
        k = self._doc().get("kinematics")
        return None if k is None else json.loads(json.dumps(k))

    @property
    def balls(self) -> List[Dict[str, Any]]:
        """Every ball as a dict (the report's ``balls``, each with its ``contacts``)."""
        return self.to_dict()["balls"]

    @property
    def contacts(self) -> List[Dict[str, Any]]:
        """Every contact of every ball as a flat list of dicts, each with its ``ball`` index."""
        out = []
        for ball in self.to_dict()["balls"]:
            for contact in ball["contacts"]:
                out.append({"ball": ball["index"], **contact})
        return out

    @property
    def stiffness(self) -> "np.ndarray":
        """The 5×5 stiffness matrix K = ∂F_ext/∂q as a ``numpy.ndarray`` (order x, y, z,
        tilt_y, tilt_z; SI units: N/m, N/rad, N m/m, N m/rad)."""
        import numpy as np

        return np.array(self._doc()["stiffness"]["matrix"], dtype=float)

    def to_pandas(self, level: str = "contacts") -> "pd.DataFrame":
        """The balls (``level="balls"``, one row per ball) or contacts (``"contacts"``, one row
        per ball and contact) as a ``pandas.DataFrame``; nested fields become dotted columns
        (``film.h_min_nm``). Needs pandas."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Result.to_pandas needs pandas: pip install pandas") from e
        if level == "balls":
            rows = [{k: v for k, v in b.items() if k != "contacts"} for b in self.balls]
        elif level == "contacts":
            rows = self.contacts
        else:
            raise ValueError('level must be "balls" or "contacts"')
        return pd.json_normalize(rows, sep=".")

    def __repr__(self) -> str:
        d = self._doc()
        return (
            f"Result(name={d['name']!r}, converged={d['converged']}, "
            f"iterations={d['iterations']}, residual_n={d['residual_n']:.3g})"
        )


def paper_case(name: str, *, analysis: Optional[str] = None) -> Case:
    """One of the paper's shipped cases: ``"4pcbb-1234"`` or ``"4pcbb-13"`` (cases/*.toml).

    ``analysis="quasi-static"`` gives the same bearing and operating point for the quasi-static
    analysis (its ``[cage]`` table, used only by the quasi-dynamic analysis, removed).
    """
    texts = {"4pcbb-1234": _native.PAPER_CASE_1234, "4pcbb-13": _native.PAPER_CASE_13}
    key = name.lower()
    if key not in texts:
        raise ValueError(f"unknown paper case {name!r}: one of {sorted(texts)}")
    case = Case(_native.NativeCase.from_text(texts[key], f"<embedded {key}.toml>", key, None))
    if analysis is None or analysis == case.analysis:
        return case
    if analysis != "quasi-static":
        raise ValueError('analysis must be "quasi-static" (or None: as shipped)')
    document = case.to_dict()
    document["model"]["analysis"] = "quasi-static"
    document.pop("cage", None)
    return Case(
        _native.NativeCase.from_json(
            json.dumps(document), f"<embedded {key}.toml, quasi-static>", key, None
        )
    )
