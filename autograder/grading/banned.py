"""The banned-names check: an AST scan of solution code, run on the trusted side.

What is checked is the code IPython actually runs: every cell goes through
IPython's own input transformation (``%magic``, ``!cmd``, ``%%cell`` magics) and,
for a one-line cell, the prefilter that turns ``time exec(...)`` into
``%time exec(...)`` (automagic). The payloads of the few magics we allow
(``%time``, ``%timeit``, ``%%capture``...) and the string arguments of
``get_ipython().run_cell`` and friends are checked in turn. Any other magic,
shell command or code that only exists at run time is refused, since it
cannot be checked.

Names are resolved through the imports and simple aliases (``n = np``) of all
the cells, so ``import numpy as np`` followed by ``np.histogram`` matches both
``np.histogram`` and ``numpy.histogram``. A banned module bans everything below
it; a banned ``pkg.func`` also bans any path below ``pkg`` that goes through
``func`` (``numpy.lib._histograms_impl.histogram``) and any attribute called
``func`` of an object that is not a standard-library module (``n.histogram``,
``self.histogram``). Star imports bring the banned names in.

Decisions, so that they are written down:

* A string (or bytes) constant containing an identifier that is a banned
  attribute (``"__code__"``, ``"f_globals"``) counts as using that attribute:
  strings are how ``getattr``/``object.__setattr__``/``attrgetter`` reach them.
  A string on its own (a docstring) is not checked: it reaches nothing, and
  docstrings cite library functions (See Also).
* A cell that does not parse, even after IPython's transformation, runs nothing
  (IPython raises ``SyntaxError`` before running it) and is skipped; a magic or
  shell command is refused before its payload's syntax matters.
* Messages use a fixed vocabulary; the only names in them are the exercise's
  banned names as written, the fixed lists below, and identifiers of at most
  40 characters (magic names).
"""
from __future__ import annotations

import ast
import re
import sys

# Always banned in solution cells: they reach around every other rule. Names of
# builtins and modules: a bare name, an import or an alias of one matches.
ALWAYS_BANNED = (
    "exec", "eval", "compile", "__import__", "importlib", "sys", "builtins", "__builtins__",
    "vars", "globals", "locals", "breakpoint", "runpy", "ctypes", "gc", "inspect", "marshal",
    "pickle", "_pickle", "shelve", "copyreg", "types", "code", "codeop", "pkgutil", "pydoc",
    "zipimport", "imp", "pkg_resources", "lazy_loader", "timeit", "doctest", "pdb", "bdb",
    "cProfile", "profile", "trace", "unittest.mock", "logging.config", "typing.get_type_hints",
    "IPython", "ipykernel", "string.Formatter", "_string", "xmlrpc", "_posixsubprocess",
    "site", "dataclasses._create_fn", "multiprocessing.util", "subprocess._fork_exec",
    "numpy.ctypeslib", "os.memfd_create", "mmap", "_ctypes", "_testcapi", "_testinternalcapi",
    "_xxsubinterpreters", "cffi", "os.symlink", "os.chdir",
)
# Module names that are also ordinary variable names: matched only through an import.
_IMPORT_ONLY = {"types", "code", "imp", "timeit", "profile", "trace", "IPython", "ipykernel"}
# ...and these are refused as attributes of anything (``os.sys``, ``print.__self__.eval``).
_BANNED_AS_ATTRIBUTE = {"sys", "builtins", "__builtins__", "importlib", "ctypes", "ctypeslib", "gc", "inspect",
                        "marshal", "pickle", "runpy", "__import__", "eval", "exec", "codeop",
                        "pkgutil", "pydoc", "lazy_loader"}
# What students may use from IPython: the display helpers.
_IPYTHON_ALLOWED = ("IPython.display", "IPython.core.display")

BANNED_ATTRIBUTES = (
    "__dict__", "__globals__", "__subclasses__", "__builtins__", "__code__", "__closure__",
    "__self__", "__traceback__", "__getattribute__", "__getattr__", "__setattr__", "__delattr__",
    "__reduce__", "__reduce_ex__", "__match_args__", "__loader__", "__spec__",
    "cell_contents", "f_locals", "f_globals", "f_builtins", "f_back", "f_code", "tb_frame", "tb_next",
    "gi_frame", "gi_code", "cr_frame", "cr_code", "ag_frame", "ag_code",
)
# The shell's own state and runners: changing them changes what later cells mean.
SHELL_ATTRIBUTES = (
    "autocall", "automagic", "input_transformers_post", "input_transformers_cleanup",
    "input_transformer_manager", "ast_transformers", "prefilter_manager", "magics_manager",
    "register_magics", "register_magic_function", "define_macro", "user_ns", "user_global_ns",
    "user_module", "ns_table", "alias_manager", "extension_manager", "set_trait", "update_config",
    "set_custom_exc", "set_hook", "builtin_trap", "safe_execfile", "safe_execfile_ipy",
    "safe_run_module", "run_ast_nodes", "runcode", "run_cell_async", "find_magic",
    "find_line_magic", "find_cell_magic",
    # IPython's event callbacks run student code inside the grader's own executes.
    "events",
)
_SHELL_COMMANDS = {"system", "system_piped", "system_raw", "getoutput"}
# Runners whose constant string argument is checked: (position of the code, is it an IPython cell).
_RUNNERS = {"run_cell": (0, True), "ex": (0, False), "ev": (0, False), "run_code": (0, False)}

# Magics allowed in a cell; their payloads are checked where they are code.
LINE_MAGICS = {"matplotlib", "time", "timeit", "precision", "pprint", "who", "whos", "autoreload",
               "load_ext", "pinfo", "pinfo2"}
CELL_MAGICS = {"time", "timeit", "capture"}
# Magics that run nothing the student chose: a one-line cell such as ``hist`` (a variable
# of that name, bound in a cell) is then read as Python, as IPython does when it is bound.
_HARMLESS_WHEN_SHADOWED = {"hist", "history", "colors", "page", "pwd", "precision", "pprint", "who",
                           "whos", "who_ls", "xmode", "lsmagic", "magic", "quickref", "pinfo", "pinfo2",
                           "pdef", "pdoc", "psource", "pfile", "psearch", "dhist", "dirs", "tb", "load",
                           "time", "timeit", "matplotlib", "env"}
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_STDLIB = frozenset(sys.stdlib_module_names)


def _bounded(name) -> str | None:
    """``name`` if it is a short identifier (safe to show), else None."""
    return name if isinstance(name, str) and len(name) <= 40 and name.isidentifier() else None


def _fold_text(node):
    """The string a ``+`` of string (or bytes) constants evaluates to, or None."""
    if isinstance(node, ast.Constant) and isinstance(node.value, (str, bytes)):
        return node.value
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
        left, right = _fold_text(node.left), _fold_text(node.right)
        if isinstance(left, str) and isinstance(right, str) or isinstance(left, bytes) and isinstance(right, bytes):
            return left + right
    return None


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


def _norm(name: str) -> str:
    return "numpy" + name[2:] if name == "np" or name.startswith("np.") else name


def _root(name: str) -> str:
    return name.split(".")[0]


class _Scope:
    """Imports and aliases shared by all the cells (they share one namespace)."""

    def __init__(self, banned):
        self.aliases: dict[str, str] = {}
        self.star_modules: list[str] = []
        self.top_level: set[str] = set()
        self.banned = list(banned)

    def learn(self, tree: ast.AST) -> None:
        for stmt in getattr(tree, "body", []):
            for target in _bound_here(stmt):
                self.top_level.add(target)
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                for a in node.names:
                    if a.asname:
                        self.aliases[a.asname] = a.name
                    else:
                        self.aliases.setdefault(_root(a.name), _root(a.name))
            elif isinstance(node, ast.ImportFrom):
                base = ("." * node.level) + (node.module or "")
                for a in node.names:
                    if a.name == "*":
                        self.star_modules.append(base)
                    else:
                        self.aliases[a.asname or a.name] = f"{base}.{a.name}"
        # Simple aliases, ``n = np`` or ``h = np.lib``: a few rounds reach chains of them.
        for _ in range(3):
            for node in ast.walk(tree):
                if isinstance(node, (ast.Assign, ast.NamedExpr)):
                    targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                    value = _dotted(node.value)
                    if value and _root(value) in self.aliases:
                        for t in targets:
                            if isinstance(t, ast.Name) and t.id != _root(value):
                                self.aliases[t.id] = self.resolve(value)

    def resolve(self, name: str) -> str:
        for _ in range(5):
            head, _, rest = name.partition(".")
            target = self.aliases.get(head)
            if target is None or target == head:
                break
            name = target + ("." + rest if rest else "")
        return name


def _bound_here(stmt: ast.stmt) -> list[str]:
    """Names that an unconditional top-level statement binds."""
    if isinstance(stmt, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
        return [stmt.name]
    if isinstance(stmt, (ast.Import, ast.ImportFrom)):
        return [_root(a.asname or a.name) for a in stmt.names if a.name != "*"]
    if isinstance(stmt, ast.Assign):
        return [n.id for t in stmt.targets for n in ast.walk(t) if isinstance(n, ast.Name)]
    if isinstance(stmt, (ast.AnnAssign, ast.AugAssign)) and isinstance(stmt.target, ast.Name):
        return [stmt.target.id]
    return []


class _Checker(ast.NodeVisitor):
    def __init__(self, scope: _Scope):
        self.scope = scope
        self.problems: set[str] = set()
        self.payloads: list[tuple[str, bool]] = []  # (code, is an IPython cell)
        self.refs: list[tuple[str, str, str | None]] = []  # (resolved name, kind, base root)
        self.handled: set[int] = set()  # ids of nodes a Call already judged

    # -- references ------------------------------------------------------------------
    def ref_attr(self, base: str | None, attr: str) -> None:
        if attr in BANNED_ATTRIBUTES or attr in SHELL_ATTRIBUTES:
            self.problems.add(f"uses the attribute {attr}")
        if attr in _BANNED_AS_ATTRIBUTE:
            self.problems.add(f"uses {attr} (never allowed in a solution)")
        self.refs.append((f"{base}.{attr}" if base else f"?.{attr}", "attr", base))

    def visit_Import(self, node):
        for a in node.names:
            self.refs.append((a.name, "import", None))

    def visit_ImportFrom(self, node):
        base = ("." * node.level) + (node.module or "")
        self.refs.append((base, "import", None))
        for a in node.names:
            if a.name != "*":
                self.refs.append((f"{base}.{a.name}", "import", None))

    def visit_Name(self, node):
        if node.id in ("getattr", "setattr", "delattr") and id(node) not in self.handled:
            self.problems.add(f"uses {node.id} with a computed name")
        if node.id == "__match_args__":
            self.problems.add("uses the attribute __match_args__")
        self.refs.append((node.id, "name", None))

    def visit_Attribute(self, node):
        attr = node.attr
        if attr in _SHELL_COMMANDS:
            self.problems.add("runs a shell command, which cannot be checked")
        elif attr in ("run_line_magic", "run_cell_magic", *_RUNNERS) and id(node) not in self.handled:
            self.problems.add("runs code built at run time, which cannot be checked")
        if attr == "__class__" and isinstance(node.ctx, (ast.Store, ast.Del)):
            self.problems.add("uses the attribute __class__")
        self.ref_attr(_dotted(node.value), attr)
        self.generic_visit(node)

    def visit_Constant(self, node):
        self._check_text(node.value)

    def visit_Expr(self, node):
        # A string on its own (a docstring) goes nowhere: it cannot hand a name to
        # anything, and docstrings cite library functions (See Also).
        if isinstance(node.value, ast.Constant):
            return
        self.generic_visit(node)

    def _check_text(self, value):
        if isinstance(value, bytes):
            value = value.decode("latin-1")
        if isinstance(value, str):
            for word in set(_IDENT.findall(value)) & set(BANNED_ATTRIBUTES + ("autocall", "automagic")):
                self.problems.add(f"uses the attribute {word}")
            # Code kept in a string ('return numpy.histogram(a)' handed to a helper
            # that compiles it) names a banned function as surely as code does.
            for bad in self.scope.banned:
                full = "numpy" + bad[2:] if bad == "np" or bad.startswith("np.") else bad
                if "." in full and re.search(r"(?<![\w.])" + re.escape(full) + r"(?![\w])", value):
                    self.problems.add(f"uses {bad} (banned in this exercise)")

    def visit_BinOp(self, node):
        # "__glob" + "als__" spells an attribute as surely as "__globals__" does.
        folded = _fold_text(node)
        if folded is not None:
            self._check_text(folded)
        self.generic_visit(node)

    def visit_keyword(self, node):
        if node.arg == "allow_pickle" and not (isinstance(node.value, ast.Constant) and node.value.value is False):
            self.problems.add("uses allow_pickle (never allowed in a solution)")
        self.generic_visit(node)

    def visit_Match(self, node):
        subject = _dotted(node.subject)
        for case in node.cases:
            self.pattern(case.pattern, subject)
        self.generic_visit(node)

    def pattern(self, pattern, base):
        if isinstance(pattern, ast.MatchClass):
            for attr, sub in zip(pattern.kwd_attrs, pattern.kwd_patterns):
                self.ref_attr(base, attr)
                self.pattern(sub, f"{base}.{attr}" if base else None)
            for sub in pattern.patterns:
                self.pattern(sub, None)
        elif isinstance(pattern, ast.MatchAs) and pattern.pattern is not None:
            self.pattern(pattern.pattern, base)
        elif isinstance(pattern, ast.MatchOr):
            for sub in pattern.patterns:
                self.pattern(sub, base)
        elif isinstance(pattern, ast.MatchSequence):
            for sub in pattern.patterns:
                self.pattern(sub, None)
        elif isinstance(pattern, ast.MatchMapping):
            for sub in pattern.patterns:
                self.pattern(sub, None)

    # -- calls -----------------------------------------------------------------------
    def visit_Call(self, node):
        func = node.func
        args = node.args
        const = [a.value if isinstance(a, ast.Constant) and isinstance(a.value, str) else None for a in args]
        if isinstance(func, ast.Name) and func.id in ("getattr", "setattr", "delattr", "hasattr"):
            self.handled.add(id(func))
            if len(args) < 2 or const[1] is None or node.keywords or any(isinstance(a, ast.Starred) for a in args):
                if func.id != "hasattr":
                    self.problems.add(f"uses {func.id} with a computed name")
            else:
                self.ref_attr(_dotted(args[0]), const[1])
        elif isinstance(func, ast.Attribute) and func.attr == "run_line_magic":
            self.handled.add(id(func))
            if len(args) != 2 or node.keywords or const[0] is None or const[1] is None:
                self.problems.add("runs code built at run time, which cannot be checked")
            else:
                self.line_magic(const[0], const[1])
        elif isinstance(func, ast.Attribute) and func.attr == "run_cell_magic":
            self.handled.add(id(func))
            if len(args) != 3 or node.keywords or None in const:
                self.problems.add("runs code built at run time, which cannot be checked")
            else:
                self.cell_magic(*const)
        elif isinstance(func, ast.Attribute) and func.attr in _RUNNERS:
            self.handled.add(id(func))
            position, is_cell = _RUNNERS[func.attr]
            if len(args) <= position or const[position] is None:
                self.problems.add("runs code built at run time, which cannot be checked")
            else:
                self.payloads.append((const[position], is_cell))
        else:
            name = _dotted(func)
            resolved = self.scope.resolve(name) if name else None
            if resolved in ("operator.attrgetter", "operator.methodcaller"):
                if not args or any(c is None for c in const[: 1 if resolved.endswith("caller") else None]):
                    self.problems.add(f"uses {resolved} with a computed name")
                else:
                    for text in const[: 1 if resolved.endswith("caller") else None]:
                        for part in text.split("."):
                            self.ref_attr(None, part)
        self.generic_visit(node)

    def line_magic(self, name: str, line: str) -> None:
        if name not in LINE_MAGICS:
            self.refuse_magic(name)
        elif name == "load_ext" and line.strip() != "autoreload":
            self.problems.add("uses the magic %load_ext, which cannot be checked")
        elif name in ("time", "timeit"):
            code = _magic_statement(name, line)
            if code is not None:
                self.payloads.append((code, True))
        elif name in ("pinfo", "pinfo2"):
            self.payloads.append((line, False))

    def cell_magic(self, name: str, line: str, body: str) -> None:
        if name not in CELL_MAGICS:
            self.refuse_magic(name)
            return
        if name in ("time", "timeit"):
            setup = _magic_statement(name, line)
            if setup:
                self.payloads.append((setup, True))
        self.payloads.append((body, True))

    def refuse_magic(self, name: str) -> None:
        shown = _bounded(name)
        if name == "!" or name in ("bash", "sh", "script", "system", "sx"):
            self.problems.add("runs a shell command, which cannot be checked")
        elif shown:
            self.problems.add(f"uses the magic %{shown}, which cannot be checked")
        else:
            self.problems.add("uses a magic that cannot be checked")


def _magic_statement(name: str, line: str) -> str | None:
    """The statement %time / %timeit run for ``line``, parsed as IPython 9 parses it."""
    try:
        if name == "timeit":
            from IPython.core.magic import Magics

            class _Options:
                options_table: dict = {}

            _, stmt = Magics.parse_options(_Options(), line, "n:r:tcp:qov:", posix=False,
                                           strict=False, preserve_non_opts=True)
            return stmt
        from IPython.core import magic_arguments
        from IPython.core.magics.execution import ExecutionMagics
        _, extra = magic_arguments.parse_argstring(ExecutionMagics.time, line, partial=True)
        return " ".join(extra)
    except ImportError:
        return line
    except BaseException:  # noqa: BLE001 - the magic would raise too: it runs nothing
        return None


def _report(refs, scope: _Scope, problems: set[str]) -> None:
    star_names = {}
    for module in scope.star_modules:
        for bad in scope.banned:
            norm = _norm(bad)
            if _root(module) == _root(norm) or _root(module) not in _STDLIB:
                star_names.setdefault(norm.split(".")[-1], module)
    for raw, kind, base in refs:
        imported = kind == "import" or _root(raw) in scope.aliases
        full = raw if kind == "import" else scope.resolve(raw)
        base_root = _root(scope.resolve(base)) if base else None
        if kind == "name" and full in star_names and full not in scope.aliases:
            full = f"{star_names[full]}.{full}"
            kind = "import"
        norm = _norm(full)
        parts = norm.split(".")
        for bad in ALWAYS_BANNED:
            if not _matches(norm, bad):
                continue
            if bad in _IMPORT_ONLY and not imported:
                continue
            if bad == "IPython" and any(_matches(norm, ok) for ok in _IPYTHON_ALLOWED):
                continue
            if bad == "IPython" and norm in ("IPython", "IPython.get_ipython") and kind == "import":
                continue
            problems.add(f"uses {bad} (never allowed in a solution)")
        for bad in scope.banned:
            want = _norm(bad)
            wparts = want.split(".")
            tail = wparts[-1]
            hit = _matches(norm, want)
            if not hit and len(wparts) > 1 and parts[0] == wparts[0] and tail in parts[1:]:
                hit = True  # a private path to the same function: numpy.lib._histograms_impl.histogram
            if not hit and kind in ("attr", "import") and parts[-1] == tail and len(parts) > 1:
                root = parts[0] if kind == "import" else base_root
                hit = root is None or root == "?" or root not in _STDLIB
            if hit:
                problems.add(f"uses {bad} (banned in this exercise)")


def _parse(code: str):
    try:
        return ast.parse(code)
    except (SyntaxError, ValueError):
        return None


def _check_tree(tree, scope: _Scope, problems: set[str], depth: int) -> None:
    checker = _Checker(scope)
    checker.visit(tree)
    problems |= checker.problems
    _report(checker.refs, scope, problems)
    if depth > 8:
        if checker.payloads:
            problems.add("runs code built at run time, which cannot be checked")
        return
    for payload, is_cell in checker.payloads:
        codes = _interpretations(payload, scope) if is_cell else [payload]
        for code in codes:
            sub = _parse(code)
            if sub is not None:
                scope.learn(sub)
                _check_tree(sub, scope, problems, depth + 1)


def find_banned(source: str, banned=()) -> list[str]:
    """Return a sorted list of messages, one per banned use found in Python ``source``.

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
    scope = _Scope(banned)
    scope.learn(tree)
    problems: set[str] = set()
    _check_tree(tree, scope, problems, 0)
    return sorted(problems)


# -- IPython's transformation --------------------------------------------------------

_prefilter = None


def _line_magic_names() -> set[str]:
    """The line magics (and aliases) of a fresh ipykernel shell, without starting one."""
    from IPython.core import magics
    from IPython.core.alias import default_aliases
    names = set(magics.BUILTIN_LAZY_MAGICS["line"]) | {"ed", "hist", "rep"}
    names |= {name for name, _ in default_aliases()}
    try:
        from ipykernel.zmqshell import KernelMagics
        names |= set(KernelMagics.magics["line"])
    except Exception:  # noqa: BLE001 - ipykernel missing: its magics are known anyway
        names |= {"edit", "clear", "less", "more", "man", "connect_info", "qtconsole", "autosave", "subshell"}
    return names


def _prefilter_manager():
    """IPython's own PrefilterManager over a stand-in for a fresh kernel's shell.

    The stand-in has the kernel's defaults (automagic on, autocall off), the
    kernel's magics and an empty user namespace.
    """
    global _prefilter
    if _prefilter is None:
        import builtins

        from IPython.core.interactiveshell import InteractiveShellABC
        from IPython.core.prefilter import PrefilterManager

        magic_names = frozenset(_line_magic_names())

        class _Shell:
            automagic = True
            autocall = 0
            autoindent = False
            indent_current_nsp = 0
            user_ns: dict = {}
            user_global_ns: dict = {}
            ns_table = {"builtin": {**builtins.__dict__, "get_ipython": None, "exit": None,
                                    "quit": None, "display": None}}
            _last_input_line = ""

            def find_magic(self, name, kind="line"):
                return name in magic_names

            def auto_rewrite_input(self, cmd):
                pass

            def _ofind(self, name):  # reached only with autocall on, which it is not
                raise RuntimeError("autocall is off in the student kernel")

        InteractiveShellABC.register(_Shell)
        _prefilter = PrefilterManager(shell=_Shell())
    return _prefilter


def _interpretations(cell: str, scope: _Scope | None = None) -> list[str]:
    """The Python IPython may run for ``cell``: usually one text, two for an ambiguous line.

    Empty if IPython itself refuses the cell (then it runs nothing).
    """
    try:
        from IPython.core.inputtransformer2 import TransformerManager
    except ImportError:  # only the grader's venv runs this; IPython comes with ipykernel
        return [cell]
    try:
        static = TransformerManager().transform_cell(cell)
    except Exception:  # noqa: BLE001 - IPython raises the same in the kernel: nothing runs
        return []
    if len(static.splitlines()) != 1:
        return [static]
    magic = _prefilter_manager().prefilter_lines(static) + "\n"
    if magic.strip() == static.strip():
        return [static]
    python = _parse(static) is not None
    head = static.strip().split(None, 1)[0].split(".")[0]
    name = head.lstrip("%")
    if python and scope is not None and head in scope.top_level and name in _HARMLESS_WHEN_SHADOWED:
        return [static]
    return [magic] + ([static] if python else [])


def _ipython_to_python(source: str) -> str:
    """IPython cell syntax (magics, ``!cmd``) as the Python the kernel would run."""
    found = _interpretations(source)
    return found[0] if found else source


def find_banned_in_cells(sources, banned=()) -> list[str]:
    """Check every cell the student wrote, as IPython would run it.

    A cell that does not parse runs nothing and is skipped; code inside allowed
    magics (``%time expr``, ``%%timeit``) is checked as well, and any other
    magic or shell command is refused.
    """
    scope = _Scope(banned)
    trees = []
    for source in sources:
        # A first pass for the names the cells bind, which decide how a one-line cell is read.
        for code in _interpretations(source):
            tree = _parse(code)
            if tree is not None:
                scope.learn(tree)
    for source in sources:
        for code in _interpretations(source, scope):
            tree = _parse(code)
            if tree is not None:
                trees.append(tree)
    for tree in trees:
        scope.learn(tree)
    problems: set[str] = set()
    for tree in trees:
        _check_tree(tree, scope, problems, 0)
    return sorted(problems)
