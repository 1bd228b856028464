"""The one scan for reference code and hidden data in student-facing files.

Reference code is every pair of consecutive body statements of a function in
``solutions/`` (docstrings dropped), compared with comments and all white
space removed and quotes unified, so that syntax highlighting, HTML escaping
and re-indentation do not hide a copy. Hidden data are the expected answers
of numeric-answer exercises.
"""
from __future__ import annotations

import ast
import html
import io
import json
import re
import tokenize
import zipfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from autograder.formats.hidden import MANIFEST, expected_folder, read_expected, read_manifest
from autograder.paths import REPO

_TAG = re.compile(r"<[^>]+>")


def squash(code: str) -> str:
    """Code without comments, white space or quote style."""
    try:
        tokens = [t for t in tokenize.generate_tokens(io.StringIO(code).readline)
                  if t.type not in (tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE,
                                    tokenize.INDENT, tokenize.DEDENT)]
        code = "".join(t.string for t in tokens)
    except (tokenize.TokenError, IndentationError, SyntaxError):
        code = re.sub(r"#[^\n]*", "", code)
    return re.sub(r"\s+", "", code).replace('"', "'")


def squash_text(text: str) -> str:
    """Visible text of HTML or notebook JSON, squashed like code."""
    text = html.unescape(_TAG.sub("", text))
    return re.sub(r"\s+", "", text).replace('"', "'").replace("\\n", "").replace("\\'", "'")


def _bodies(tree: ast.AST):
    """Every statement list inside a function (its body and nested blocks)."""
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for inner in ast.walk(node):
                for name in ("body", "orelse", "finalbody"):
                    block = getattr(inner, name, None)
                    if isinstance(block, list) and block and isinstance(block[0], ast.stmt):
                        yield block


def _is_docstring(stmt: ast.stmt) -> bool:
    return isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Constant) and isinstance(stmt.value.value, str)


def reference_windows(package: Path = REPO / "solutions") -> dict[str, str]:
    """Squashed pairs of consecutive reference statements -> where they come from."""
    windows = {}
    for path in sorted(package.rglob("*.py")):
        source = path.read_text()
        tree = ast.parse(source)
        for block in _bodies(tree):
            stmts = [s for s in block if not _is_docstring(s)]
            for a, b in zip(stmts, stmts[1:]):
                text = squash(ast.get_source_segment(source, a) + "\n" + ast.get_source_segment(source, b))
                windows[text] = f"{path.relative_to(package.parent)}:{a.lineno}"
    return windows


@dataclass
class Finding:
    file: str
    where: str


def student_facing_files(roots) -> list[Path]:
    """Every file under ``roots``: any of them may carry code, whatever its name says."""
    files = []
    for root in roots:
        files += [p for p in sorted(Path(root).rglob("*")) if p.is_file()]
    return files


def _members(name: str, data: bytes, depth: int = 0):
    """``(name, lower-case suffix, text)`` of a file, and of every member of a zip (nested ones too)."""
    suffix = PurePosixPath(name).suffix.lower()
    if data[:4] == b"PK\x03\x04" and depth < 3:
        with zipfile.ZipFile(io.BytesIO(data)) as zf:
            for member in zf.namelist():
                yield from _members(f"{name}!{member}", zf.read(member), depth + 1)
        return
    yield name, suffix, data.decode(errors="replace")


def _texts(path: Path):
    """``(name, suffix, text)`` of a student-facing file, or of every member of a zip (the book's downloads)."""
    yield from _members(str(path), path.read_bytes())


def scan(roots, windows: dict[str, str] | None = None, secrets=()) -> list[Finding]:
    """Return a finding for every reference window or secret found under ``roots`` (zips included)."""
    windows = reference_windows() if windows is None else windows
    findings = []
    for name, suffix, raw in (t for f in student_facing_files(roots) for t in _texts(f)):
        path = name
        if suffix == ".ipynb":
            try:
                nb = json.loads(raw)
            except ValueError:
                nb = {"cells": [{"source": raw, "outputs": []}]}
            raw = "\n".join("".join(c.get("source", "")) + json.dumps(c.get("outputs", [])) for c in nb["cells"])
        text = squash_text(raw)
        for window, where in windows.items():
            if window in text:
                findings.append(Finding(str(path), f"reference code from {where}"))
        for secret in secrets:
            if secret in text:
                findings.append(Finding(str(path), f"hidden data {secret[:40]}"))
    return findings


def hidden_answer_secrets(course) -> list[str]:
    """Squashed literals of the expected answers of numeric-answer exercises."""
    secrets = []
    for path in sorted(Path(course.root, "hidden").rglob(MANIFEST)):
        manifest = read_manifest(path.parent)
        for test_id, entry in manifest.tests.items():
            if entry.kind != "answers":
                continue
            for case in entry.cases:
                value = read_expected(expected_folder(path.parent, test_id, case.id)).parts[0]
                if value.size >= 4:
                    secrets.append(squash(repr(value.tolist())))
    return secrets
