"""The hidden folder of one notebook: the manifest, the inputs and the expected values.

``COURSE/hidden/<assignment>/<notebook>/`` is written by ``build`` and read by
the trusted side only::

    manifest.json                              which tests, cases, points and banned names
    inputs/<test id>/<case>.json (+ .npy)      what the in-kernel collection step may read
    expected/<test id>/<case>/meta.json        how to compare (structure, dtype rule, tolerances)
    expected/<test id>/<case>/<i>.npy          the reference's result, part by part

Everything is ``.npy`` (``allow_pickle=False``) or JSON, never pickle. The
in-kernel collector reads ``inputs/`` by this layout without importing this
module (it imports nothing of the project; see ``autograder/in_kernel``).
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

MANIFEST = "manifest.json"


@dataclass(frozen=True)
class CaseRef:
    """One hidden case: its id (a folder name) and the label shown in feedback."""

    id: str
    label: str


@dataclass(frozen=True)
class TestEntry:
    """One autograded test cell and the solution cell it grades.

    ``kind`` is ``"call"`` (the collection step calls ``function`` on each
    case's inputs) or ``"answers"`` (each case is a variable the student sets).
    """

    solution: str
    points: float
    kind: str
    function: str | None
    banned: list[str] = field(default_factory=list)
    cases: list[CaseRef] = field(default_factory=list)


@dataclass(frozen=True)
class Manifest:
    notebook: str
    tests: dict[str, TestEntry] = field(default_factory=dict)

    def collection_plan(self) -> list[dict]:
        """What the collection step asks for: functions with case ids, or variable names."""
        plan = []
        for test_id, entry in self.tests.items():
            item = {"test": test_id, "kind": entry.kind, "cases": [c.id for c in entry.cases]}
            if entry.kind == "call":
                item["function"] = entry.function
            plan.append(item)
        return plan

    def guard_plan(self) -> dict:
        """What the in-kernel guard traps: each graded function's banned names."""
        functions: dict[str, list[str]] = {}
        for entry in self.tests.values():
            if entry.kind == "call" and entry.banned:
                names = functions.setdefault(entry.function, [])
                names += [b for b in entry.banned if b not in names]
        return {"functions": functions}


def write_manifest(root: Path, manifest: Manifest) -> None:
    root.mkdir(parents=True, exist_ok=True)
    (root / MANIFEST).write_text(json.dumps(asdict(manifest), indent=1))


def read_manifest(root: Path) -> Manifest | None:
    """The manifest of a hidden folder, or None if the notebook has no hidden cases."""
    path = root / MANIFEST
    if not path.exists():
        return None
    data = json.loads(path.read_text())
    tests = {tid: TestEntry(**{**e, "cases": [CaseRef(**c) for c in e["cases"]]})
             for tid, e in data["tests"].items()}
    return Manifest(data["notebook"], tests)


# --- inputs ------------------------------------------------------------------

def _save_value(folder: Path, stem: str, value):
    """Store one argument: arrays as .npy, plain literals inline in JSON."""
    if isinstance(value, (np.ndarray, np.generic)):
        name = f"{stem}.npy"
        np.save(folder / name, np.asarray(value), allow_pickle=False)
        return {"npy": name}
    json.dumps(value)  # raises for anything that is not a plain literal
    return {"value": value}


def write_call_inputs(folder: Path, case_id: str, args: tuple, kwargs: dict) -> None:
    """``<case>.json`` naming each argument, with its arrays beside it as ``.npy``."""
    folder.mkdir(parents=True, exist_ok=True)
    record = {
        "args": [_save_value(folder, f"{case_id}.a{i}", a) for i, a in enumerate(args)],
        "kwargs": {k: _save_value(folder, f"{case_id}.k_{k}", v) for k, v in kwargs.items()},
    }
    (folder / f"{case_id}.json").write_text(json.dumps(record))


# --- expected values ---------------------------------------------------------

@dataclass(frozen=True)
class Expected:
    """How one case's answer is compared, and the reference's parts."""

    structure: str  # "single" or "tuple"
    parts: list[np.ndarray]
    exact_dtype: bool
    rtol: float
    atol: float
    # A numeric-answer cell is a value: compared by value across int, uint and
    # float kinds, whatever literal the student wrote (a list, a tuple, 9 or 9.0).
    by_value: bool = False


def to_parts(value) -> tuple[str, list[np.ndarray]]:
    """Split a result into ``("tuple" | "single", [ndarray, ...])``."""
    if isinstance(value, tuple):
        return "tuple", [np.asarray(v) for v in value]
    return "single", [np.asarray(value)]


def write_expected(folder: Path, value, *, exact_dtype=False, rtol=1e-7, atol=1e-9, by_value=False) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    structure, parts = to_parts(value)
    for i, part in enumerate(parts):
        np.save(folder / f"{i}.npy", part, allow_pickle=False)
    meta = {"structure": structure, "parts": len(parts), "exact_dtype": exact_dtype,
            "rtol": rtol, "atol": atol, "by_value": bool(by_value)}
    (folder / "meta.json").write_text(json.dumps(meta))


def read_expected(folder: Path) -> Expected:
    meta = json.loads((folder / "meta.json").read_text())
    parts = [np.load(folder / f"{i}.npy", allow_pickle=False) for i in range(meta["parts"])]
    return Expected(meta["structure"], parts, meta["exact_dtype"], meta["rtol"], meta["atol"],
                    bool(meta.get("by_value", False)))


def expected_folder(root: Path, test_id: str, case_id: str) -> Path:
    return root / "expected" / test_id / case_id


def inputs_folder(root: Path) -> Path:
    return root / "inputs"
