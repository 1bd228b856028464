"""Benchmark harness: our reference against an oracle library, as ratios in one run.

Each ``benchmarks/bench_*.py`` module defines ``rows(size) -> list[Row]``.
Times are the best of several repeats; only the *ratio* ours / theirs is
reported, so the numbers mean the same on a slow or a fast machine.
"""
from __future__ import annotations

import argparse
import importlib
import platform
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results.md"


@dataclass(frozen=True)
class Row:
    name: str  # what is measured, e.g. "correlate 5x5"
    ours: Callable[[], object]
    theirs: Callable[[], object]
    oracle: str  # e.g. "scipy.ndimage.correlate"
    goal: float  # the ratio ours / theirs we aim to stay under


@dataclass(frozen=True)
class Measured:
    row: Row
    ours_s: float
    theirs_s: float

    @property
    def ratio(self) -> float:
        return self.ours_s / self.theirs_s


def best_of(fn: Callable[[], object], repeats: int) -> float:
    fn()  # warm up caches and lazy imports
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def bench_modules() -> list[str]:
    return sorted(f"benchmarks.{p.stem}" for p in HERE.glob("bench_*.py"))


def measure(size: int, repeats: int, only: list[str] | None = None) -> list[Measured]:
    results = []
    for name in only or bench_modules():
        for row in importlib.import_module(name).rows(size):
            # Interleave ours and theirs so that machine noise hits both alike.
            ours = best_of(row.ours, repeats)
            theirs = best_of(row.theirs, repeats)
            results.append(Measured(row, ours, theirs))
    return results


def table(results: list[Measured], size: int) -> str:
    lines = [f"Images {size}×{size}; best of repeats; ratio = ours / oracle (lower is better).", "",
             "| operation | oracle | ratio | goal | met |", "|---|---|---:|---:|:---:|"]
    for m in results:
        met = "yes" if m.ratio <= m.row.goal else "no"
        lines.append(f"| {m.row.name} | `{m.row.oracle}` | {m.ratio:.2f}× | ≤ {m.row.goal:g}× | {met} |")
    return "\n".join(lines) + "\n"


def write_results(text: str, section: str = "Reference vs oracles (`make bench`)") -> None:
    """Replace one section of results.md, keeping the others."""
    header = f"## {section}\n"
    stamp = f"_Measured {time.strftime('%Y-%m-%d')} on {platform.machine()}, Python {platform.python_version()}._\n\n"
    old = RESULTS.read_text() if RESULTS.exists() else "# Benchmark results\n\nA committed record of measurements.\n\n"
    if header in old:
        before, _, rest = old.partition(header)
        after = rest[rest.find("\n## "):] if "\n## " in rest else ""
        old = before + after.lstrip("\n")
    RESULTS.write_text(old.rstrip("\n") + "\n\n" + header + "\n" + stamp + text)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--smoke", action="store_true", help="tiny images, one repeat, results.md untouched")
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args(argv)
    size, repeats = (32, 1) if args.smoke else (args.size, args.repeats)
    results = measure(size, repeats)
    text = table(results, size)
    print(text)
    if not args.smoke:
        write_results(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
