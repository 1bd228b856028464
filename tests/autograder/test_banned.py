"""The static banned-names check (autograder/banned.py), in process: one behaviour per test."""
from __future__ import annotations

import json

import pytest

from autograder.grading import banned

from autograder.authoring import inline
from autograder.grading.banned import find_banned, find_banned_in_cells
from autograder.qa.sample_class import solved_notebook

HIST = ["np.histogram", "numpy.histogram", "skimage", "cv2"]
FILTER = ["scipy.ndimage", "scipy.signal", "np.convolve", "numpy.convolve", "np.correlate", "numpy.correlate",
          "cv2", "skimage"]


def check(*cells, banned=HIST):
    return find_banned_in_cells(list(cells), banned)


def has(problems, text):
    return any(text in p for p in problems)


# -- the red team's bypasses -----------------------------------------------------------

def test_star_import_brings_the_banned_name():
    assert has(check("from numpy import *\nh = histogram([1])"), "uses numpy.histogram")


def test_private_module_path_to_the_same_function():
    assert has(check("import numpy\nnumpy.lib._histograms_impl.histogram([1])"), "uses numpy.histogram")


def test_private_module_imported_under_an_alias():
    assert has(check("import numpy.lib._histograms_impl as hi\nhi.histogram([1])"), "uses numpy.histogram")


def test_private_module_from_import():
    assert has(check("from numpy.lib._histograms_impl import histogram as h"), "uses numpy.histogram")


def test_match_class_pattern_reads_the_attribute():
    assert has(check("import numpy as np\nmatch np:\n    case object(histogram=h):\n        pass"), "uses numpy.histogram")


def test_nested_match_class_pattern():
    cell = "import numpy as np\nmatch np:\n    case object(lib=object(_histograms_impl=object(histogram=h))):\n        pass"
    assert has(check(cell), "uses numpy.histogram")


def test_getattr_as_a_value():
    assert has(check("import functools, numpy as np\nh = functools.reduce(getattr, ['histogram'], np)"),
               "uses getattr with a computed name")


def test_getattr_renamed():
    assert has(check("g = getattr\ng(np, name)"), "uses getattr with a computed name")


def test_run_cell_payload_is_checked():
    assert has(check("get_ipython().run_cell('import numpy\\nHH = numpy.histogram')"), "uses numpy.histogram")


def test_run_cell_with_a_computed_string():
    assert has(check("get_ipython().run_cell('np.histo' + 'gram')"), "cannot be checked")


def test_ex_and_ev_payloads_are_checked():
    assert has(check("get_ipython().ex('import cv2')"), "uses cv2")
    assert has(check("get_ipython().ev('np.histogram')"), "uses numpy.histogram")


def test_bare_builtins_name():
    assert has(check("h = __builtins__.eval('np.histo' + 'gram')"), "uses __builtins__")


def test_vars_of_a_module():
    assert has(check("import numpy as np\nh = vars(np)['histo' + 'gram']"), "uses vars")


def test_runpy():
    assert has(check("import runpy\nh = runpy.run_path('/tmp/h.py')['H']"), "uses runpy")


def test_automagic_time_exec():
    assert has(check('time exec("import numpy; HH = numpy.histogram")'), "uses exec")


def test_automagic_time_import_sys():
    assert has(check("time import sys"), "uses sys")


# -- more ways around ------------------------------------------------------------------

def test_alias_by_assignment():
    assert has(check("import numpy as np\nn = np\nn.histogram([1])"), "uses numpy.histogram")


def test_import_in_one_cell_use_in_another():
    assert has(check("import numpy as n", "n.histogram([1])"), "uses numpy.histogram")


def test_attribute_of_an_unknown_object_named_like_a_banned_function():
    assert has(check("mods = [np]\nmods[0].histogram([1])"), "uses numpy.histogram")


def test_getattr_of_a_dunder_with_a_constant_name():
    assert check("def f(): pass\ngetattr(f, '__code__')") == ["uses the attribute __code__"]


def test_string_spelling_a_banned_attribute():
    assert check("name = '__globals__'") == ["uses the attribute __globals__"]


def test_object_setattr_is_refused():
    assert has(check("object.__setattr__(f, name, g)"), "uses the attribute __setattr__")


def test_frame_attributes():
    for attr in ("f_globals", "f_locals", "f_back", "tb_frame", "gi_frame", "cell_contents", "__closure__"):
        assert has(check(f"x = y.{attr}"), f"uses the attribute {attr}"), attr


def test_attrgetter_with_a_computed_name():
    assert check("import operator\noperator.attrgetter(name)(np)") == ["uses operator.attrgetter with a computed name"]


def test_attrgetter_with_a_banned_name():
    assert has(check("from operator import attrgetter\nattrgetter('histogram')(np)"), "uses numpy.histogram")


def test_methodcaller_with_a_computed_name():
    assert has(check("import operator\noperator.methodcaller(name)"), "uses operator.methodcaller with a computed name")


@pytest.mark.parametrize("module", ["importlib", "ctypes", "gc", "inspect", "marshal", "pickle", "types", "code",
                                    "codeop", "pkgutil", "pydoc", "timeit"])
def test_modules_never_allowed(module):
    assert has(check(f"import {module}"), f"uses {module} (never allowed in a solution)")


@pytest.mark.parametrize("name", ["globals", "locals", "vars", "eval", "exec", "compile", "__import__"])
def test_builtins_never_allowed(name):
    assert has(check(f"x = {name}()"), f"uses {name} (never allowed in a solution)")


def test_sys_as_an_attribute():
    assert has(check("import os\nos.sys.modules['numpy']"), "uses sys (never allowed in a solution)")


def test_allow_pickle():
    assert has(check("import numpy as np\nf = np.load('f.npy', allow_pickle=True).item()"), "uses allow_pickle")


def test_ipython_internals():
    assert has(check("from IPython.core.macro import Macro"), "uses IPython")


def test_shell_state():
    assert check("get_ipython().autocall = 2") == ["uses the attribute autocall"]
    assert has(check("get_ipython().input_transformers_post.append(f)"), "uses the attribute input_transformers_post")


def test_match_args():
    assert has(check("class M:\n    __match_args__ = ('histogram',)"), "uses the attribute __match_args__")


# -- magics and shell commands ----------------------------------------------------------

def test_line_magic_payload():
    assert check("%time import cv2") == ["uses cv2 (banned in this exercise)"]


def test_timeit_options_then_payload():
    assert has(check("%timeit -n 3 -r 2 np.histogram(x)"), "uses numpy.histogram")


def test_cell_magic_payload():
    assert has(check("%%time\nh = np.histogram(x)"), "uses numpy.histogram")


def test_timeit_cell_magic_setup_line():
    assert has(check("%%timeit import cv2\nf(x)"), "uses cv2")


def test_capture_body_is_an_ipython_cell():
    assert check("%%capture out\n%%bash\nls") == ["runs a shell command, which cannot be checked"]


def test_magic_inside_a_magic():
    assert has(check("%time get_ipython().run_line_magic('time', 'import cv2')"), "uses cv2")


@pytest.mark.parametrize("cell", ["!ls", "x = !ls", "%%bash\nls", "%%script bash\nls", "%system ls", "%sx ls"])
def test_shell_commands_are_refused(cell):
    assert check(cell) == ["runs a shell command, which cannot be checked"]


@pytest.mark.parametrize("cell, magic", [("%%writefile x.py\nimport cv2", "writefile"), ("%run x.py", "run"),
                                         ("%load_ext mymodule", "load_ext"), ("%macro m 1", "macro"),
                                         ("run x.py", "run"), ("cat x", "cat"), ("%%python3\nimport cv2", "python3")])
def test_other_magics_are_refused(cell, magic):
    assert check(cell) == [f"uses the magic %{magic}, which cannot be checked"]


def test_a_computed_magic_is_refused():
    assert check("get_ipython().run_line_magic(m, 'x')") == ["runs code built at run time, which cannot be checked"]


def test_a_syntax_error_runs_nothing_and_is_skipped():
    assert check("def f(:\n    return np.histogram(x)") == []


def test_a_shadowed_builtin_line_is_python_not_a_magic():
    # ``exec`` is a builtin, so IPython does not read ``exec 'x'`` as a magic: a SyntaxError, nothing runs.
    assert check("exec 'x'") == []


def test_a_one_line_cell_with_a_trailing_comment_line_is_not_prefiltered():
    assert check("time exec('import cv2')\n# note") == []


def test_find_banned_keeps_its_messages():
    assert find_banned("import numpy as np\nh = np.histogram([1])", ["numpy.histogram"]) == [
        "uses numpy.histogram (banned in this exercise)"]
    assert find_banned("x = getattr(obj, name)") == ["uses getattr with a computed name"]
    assert find_banned("import sys") == ["uses sys (never allowed in a solution)"]
    assert find_banned("f.__code__ = g") == ["uses the attribute __code__"]


def test_messages_never_echo_student_text():
    problems = check("%%" + "x" * 200 + "\nbody", "get_ipython().run_line_magic('a b c', '')")
    assert problems == ["uses a magic that cannot be checked"]


# -- honest code ------------------------------------------------------------------------

@pytest.mark.parametrize("cell", [
    "%matplotlib inline",
    "import numpy as np\nimport matplotlib.pyplot as plt\nplt.imshow(np.zeros((4, 4)), cmap='gray')\nplt.show()",
    "%time result = equalize_histogram(image)",
    "%timeit -n 10 equalize_histogram(image)",
    "%%time\nresult = equalize_histogram(image)",
    "%%timeit\nequalize_histogram(image)",
    "%%capture\nprint('quiet')",
    "%precision 3",
    "%who",
    "%load_ext autoreload\n%autoreload 2",
    "np.pad?",
    "def helper(values):\n    return [v * 2 for v in values if v]\nprint(f'{helper([1, 2])!r:>10}')",
    "from dataclasses import dataclass\n@dataclass\nclass Table:\n    counts: list\n    total: int = 0",
    "class Acc:\n    def __init__(self):\n        self.n = 0\n    def add(self, x):\n        self.n += x\n        return self",
    "import signal\nsignal.signal(signal.SIGALRM, signal.SIG_DFL)",
    "code = 3\ntypes = ['a']\nprofile = np.ones(3)\nprofile /= profile.sum()",
    "def histogram(image):\n    counts = np.zeros(256, int)\n    for v in image.ravel():\n        counts[v] += 1\n    return counts\nhistogram(img)",
    "counts = np.cumsum(np.bincount(image.ravel(), minlength=256))",
    "from IPython.display import display, Markdown\ndisplay(Markdown('**done**'))",
    "x = 1 if a else 2\nwith open('notes.txt', 'w') as f:\n    f.write('hello')",
])
def test_honest_cells_pass(cell):
    assert check(cell) == []


def test_a_variable_named_like_a_magic_shown_alone():
    # ``hist`` is bound in a cell, so IPython shows the variable; it is not the %hist magic.
    assert check("hist = np.zeros(256)", "hist") == []


def test_reference_solutions_pass_their_own_rules():
    for name in ("equalize_histogram", "gray_histogram", "classify_histogram", "invert_contrast"):
        assert find_banned(inline.closure(f"solutions.intensity.{name}"),
                           ["numpy.histogram", "numpy.unique", "skimage", "cv2"]) == [], name
    for name in ("correlate", "convolve", "gaussian_blur", "compose_kernels"):
        assert find_banned(inline.closure(f"solutions.filtering.{name}"), FILTER) == [], name


def test_solved_notebooks_pass(released_course):
    course = released_course
    for assignment in sorted(p.name for p in (course.root / "release").iterdir()):
        for path in sorted(course.release(assignment).glob("*.ipynb")):
            nb = solved_notebook(course, assignment, path.stem)
            written = [c.source for c in nb.cells
                       if c.cell_type == "code" and not c.metadata.get("nbgrader", {}).get("locked")]
            manifest = course.hidden(assignment, path.stem) / "manifest.json"
            tests = json.loads(manifest.read_text())["tests"] if manifest.exists() else {}
            for test_id, entry in tests.items():
                assert find_banned_in_cells(written, entry["banned"]) == [], (assignment, test_id)


def test_the_lists_shown_to_students_exist():
    assert "sys" in banned.ALWAYS_BANNED and "__code__" in banned.BANNED_ATTRIBUTES


@pytest.mark.parametrize("source, problem", [
    ("import string\nh = string.Formatter().get_field('0.histo' + 'gram', (np,), {})[0]", "uses string.Formatter"),
    ("from xmlrpc.server import resolve_dotted_attribute as r\nh = r(np, 'histo' + 'gram')", "uses xmlrpc"),
    ("g = getattr(f, '__glob' + 'als__')", "uses the attribute __globals__"),
    ("import _posixsubprocess", "uses _posixsubprocess"),
])
def test_routes_found_by_the_second_review(source, problem):
    assert any(problem in m for m in find_banned("import numpy as np\n" + source, ["numpy.histogram"]))


@pytest.mark.parametrize("source, problem", [
    ("import dataclasses\nh = dataclasses._create_fn('h', ('a',), ['return numpy.histogram(a)[0]'])", "uses numpy.histogram"),
    ("import site\nsite.addsitedir('/tmp')", "uses site"),
])
def test_routes_found_by_the_third_review(source, problem):
    assert any(problem in m for m in find_banned("import numpy as np\n" + source, ["numpy.histogram"]))


def test_a_banned_name_in_ordinary_text_is_fine_when_it_is_not_dotted():
    # "histogram" alone is a word students write in comments and strings.
    assert find_banned("title = 'my histogram'", ["numpy.histogram"]) == []
