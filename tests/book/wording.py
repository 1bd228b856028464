"""The no-copying check: runs of 8 or more consecutive words shared with the seed."""
from __future__ import annotations

import re

RUN = 8


def words(text: str) -> list[str]:
    # Rejoin hyphenated line breaks first ("con-\ntrast" -> "contrast").
    text = re.sub(r"(\w)-\s*\n\s*(\w)", r"\1\2", text)
    # Single letters are left out: they are the variables of formulas, not prose.
    return re.findall(r"[a-z]{2,}", text.lower())


def shingles(text: str, n: int = RUN) -> set[tuple[str, ...]]:
    w = words(text)
    return {tuple(w[i:i + n]) for i in range(len(w) - n + 1)}


def prose_of_seed(seed: str) -> str:
    """The seed without its bibliography and its numeric table rows."""
    kept = []
    for line in seed.splitlines():
        if line.strip().startswith("[") and re.match(r"\[\d+\]", line.strip()):
            continue  # bibliography entry
        if len(re.findall(r"\d+", line)) >= 4 and len(re.findall(r"[A-Za-z]{3,}", line)) <= 4:
            continue  # a numeric table row
        kept.append(line)
    return "\n".join(kept)


def shared_runs(text: str, seed: str) -> list[str]:
    common = shingles(text) & shingles(prose_of_seed(seed))
    return sorted(" ".join(s) for s in common)
