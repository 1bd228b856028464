"""The banned-names check: an AST scan of solution code, run on the trusted side.

Names are resolved through the cell's own imports, so ``import numpy as np``
followed by ``np.histogram`` matches both ``np.histogram`` and
``numpy.histogram``. A banned module bans everything below it.
"""
from __future__ import annotations

import ast

# Always banned in solution cells: they reach around every other rule.
ALWAYS_BANNED = ("exec", "eval", "compile", "__import__", "importlib", "sys", "builtins")
BANNED_ATTRIBUTES = ("__dict__", "__globals__", "__subclasses__", "__builtins__", "__code__")


def _dotted(node: ast.AST) -> str | None:
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if isinstance(node, ast.Name):
        parts.append(node.id)
        return ".".join(reversed(parts))
    return None


def _matches(name: str, banned: str) -> bool:
    return name == banned or name.startswith(banned + ".")


def find_banned(source: str, banned=()) -> list[str]:
    """Return a sorted list of messages, one per banned use found in ``source``.

    Examples
    --------
    >>> find_banned("import numpy as np\\nh = np.histogram([1])", ["numpy.histogram"])
    ['uses numpy.histogram (banned in this exercise)']
    >>> find_banned("x = getattr(obj, name)")
    ['uses getattr with a computed name']
    """
    try:
        tree = ast.parse(source)
    except SyntaxError as exc:
        return [f"does not parse: {exc.msg} (line {exc.lineno})"]
    aliases: dict[str, str] = {}
    used: set[str] = set()
    problems: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                aliases[(a.asname or a.name).split(".")[0]] = a.name if a.asname else a.name.split(".")[0]
                used.add(a.name)
        elif isinstance(node, ast.ImportFrom):
            base = ("." * node.level) + (node.module or "")
            used.add(base)
            for a in node.names:
                aliases[a.asname or a.name] = f"{base}.{a.name}"
                used.add(f"{base}.{a.name}")
        elif isinstance(node, ast.Attribute):
            if node.attr in BANNED_ATTRIBUTES:
                problems.add(f"uses the attribute {node.attr}")
            dotted = _dotted(node)
            if dotted:
                used.add(dotted)
        elif isinstance(node, ast.Name):
            used.add(node.id)
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "getattr":
            if len(node.args) < 2 or not isinstance(node.args[1], ast.Constant):
                problems.add("uses getattr with a computed name")
            else:
                target = _dotted(node.args[0])
                if target:
                    used.add(f"{target}.{node.args[1].value}")
    resolved = set(used)
    for name in used:
        head, _, rest = name.partition(".")
        if head in aliases:
            resolved.add(aliases[head] + ("." + rest if rest else ""))
    for name in resolved:
        for bad in ALWAYS_BANNED:
            if _matches(name, bad):
                problems.add(f"uses {bad} (never allowed in a solution)")
        for bad in banned:
            if _matches(name, bad):
                problems.add(f"uses {bad} (banned in this exercise)")
    return sorted(problems)


def _ipython_to_python(source: str) -> str:
    """IPython cell syntax (magics, ``!cmd``) as the Python the kernel would run."""
    try:
        from IPython.core.inputtransformer2 import TransformerManager
    except ImportError:  # only the grader's venv runs this; IPython comes with ipykernel
        return source
    return TransformerManager().transform_cell(source)


def _magic_payloads(source: str) -> list[str]:
    """Code hidden in magics: the string arguments of run_line_magic / run_cell_magic."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return []
    found = []
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                and node.func.attr in ("run_line_magic", "run_cell_magic")):
            found += [a.value for a in node.args[1:] if isinstance(a, ast.Constant) and isinstance(a.value, str)]
    return found


def find_banned_in_cells(sources, banned=()) -> list[str]:
    """Check every cell the student wrote; a cell that does not parse runs nothing and is skipped.

    Code inside magics (``%time expr``, ``%%timeit``) is checked as well.
    """
    problems: set[str] = set()
    queue = [_ipython_to_python(s) for s in sources]
    while queue:
        code = queue.pop()
        try:
            ast.parse(code)
        except SyntaxError:
            continue
        problems.update(find_banned(code, banned))
        queue += [_ipython_to_python(p) for p in _magic_payloads(code)]
    return sorted(problems)
