"""Hidden cases as data: inputs made once from a seed, answers made by the reference.

An exercise's ``cases.py`` returns :class:`Call` objects (inputs only). The
build calls the reference on them and writes two separate folders:

``inputs/<test id>/<case>.json`` (+ ``.npy`` arrays)
    what the kernel's final collection step may read;
``expected/<test id>/<case>/``
    the reference's results, read only by the trusted scorer.

Everything is stored as ``.npy`` (``allow_pickle=False``) or JSON, never pickle.
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass(frozen=True)
class Call:
    """One hidden case of a function exercise: ``function(*args, **kwargs)``.

    ``exact_dtype`` demands the reference's dtype itself, not just its kind;
    ``rtol``/``atol`` apply to floating-point results only.
    """

    label: str
    args: tuple = ()
    kwargs: dict = field(default_factory=dict)
    exact_dtype: bool = False
    rtol: float = 1e-7
    atol: float = 1e-9


def rng_for(*names: str) -> np.random.Generator:
    """A generator seeded from names alone, so every build makes the same inputs."""
    digest = hashlib.sha256("/".join(names).encode()).digest()
    return np.random.default_rng(int.from_bytes(digest[:8], "little"))


def to_parts(value) -> tuple[str, list[np.ndarray]]:
    """Split a result into ``("tuple" | "single", [ndarray, ...])``."""
    if isinstance(value, tuple):
        return "tuple", [np.asarray(v) for v in value]
    return "single", [np.asarray(value)]


def _save_value(folder: Path, stem: str, value):
    """Store one argument: arrays as .npy, plain literals inline in JSON."""
    if isinstance(value, np.ndarray) or isinstance(value, np.generic):
        name = f"{stem}.npy"
        np.save(folder / name, np.asarray(value), allow_pickle=False)
        return {"npy": name}
    json.dumps(value)  # raises for anything that is not a plain literal
    return {"value": value}


def write_call_inputs(folder: Path, case_id: str, call: Call) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    record = {
        "args": [_save_value(folder, f"{case_id}.a{i}", a) for i, a in enumerate(call.args)],
        "kwargs": {k: _save_value(folder, f"{case_id}.k_{k}", v) for k, v in call.kwargs.items()},
    }
    (folder / f"{case_id}.json").write_text(json.dumps(record))


def write_expected(folder: Path, value, *, exact_dtype=False, rtol=1e-7, atol=1e-9) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    structure, parts = to_parts(value)
    for i, part in enumerate(parts):
        np.save(folder / f"{i}.npy", part, allow_pickle=False)
    meta = {"structure": structure, "parts": len(parts), "exact_dtype": exact_dtype,
            "rtol": rtol, "atol": atol}
    (folder / "meta.json").write_text(json.dumps(meta))
