"""Hidden cases as data: inputs made once from a seed, answers made by the reference.

An exercise's ``cases.py`` returns :class:`Call` objects (inputs only). The
build calls the reference on them and writes the inputs and the reference's
results into the notebook's hidden folder (:mod:`autograder.formats.hidden`).
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass, field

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
