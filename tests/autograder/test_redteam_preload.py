"""Red-team probes of the collector's preload (commit 51e61d3), graded for real in the sandbox.

Each submission is the ch3-edges reference with one edit. Every one must end with a
recorded reason (or full marks for an honest one), within the batch's deadline.
"""
import os
import time

import nbformat
import pytest

from autograder.grading.banned import find_banned_in_cells
from autograder.qa.sample_class import cell_by_id, solved_notebook

from ..conftest import run_autograder
from .records import plain

pytestmark = pytest.mark.xdist_group("redteam-preload")

ASSIGNMENT, NAME = "ch3-edges", "gradients"
WRAP = ("\n\n_reference_gradient = gradient\n\n\n"
        "def gradient(image, **options):\n"
        "{body}"
        "    return _reference_gradient(image, **options)\n")

EDITS = {
    "reference": lambda source: source,
    # preload's isinstance() on a global reads its __class__: a dead weakref.proxy raises there.
    "dead-proxy": lambda source: source + ("\n\nimport weakref\n\n\nclass _Gone:\n    pass\n\n\n"
                                           "_proxy = weakref.proxy(_Gone())\n"),
    # ...and a __class__ property runs the student's code in the kernel's main thread, plan present.
    "class-hang": lambda source: source + ("\n\nimport time\n\n\nclass _Slow:\n    @property\n"
                                           "    def __class__(self):\n        time.sleep(3600)\n"
                                           "        return _Slow\n\n\n_slow = _Slow()\n"),
    # Honest habits preload does not reach: an import in a cached helper, in a staticmethod.
    "lru-helper": lambda source: source + (
        "\n\nimport functools\n\n\n@functools.lru_cache\ndef _hue():\n    import colorsys\n"
        "    return colorsys.rgb_to_hsv(1.0, 0.0, 0.0)\n" + WRAP.format(body="    assert _hue() == (0.0, 1.0, 1.0)\n")),
    "staticmethod-helper": lambda source: source + (
        "\n\nclass _Tools:\n    @staticmethod\n    def hue():\n        import colorsys\n"
        "        return colorsys.rgb_to_hsv(1.0, 0.0, 0.0)\n" + WRAP.format(body="    assert _Tools.hue() == (0.0, 1.0, 1.0)\n")),
}


ONLY = os.environ.get("CVC_REDTEAM_ONLY")
if ONLY:
    EDITS = {k: v for k, v in EDITS.items() if k in ONLY.split(",")}


@pytest.fixture(scope="module")
def graded(released_course):
    course = released_course
    for name, edit in EDITS.items():
        nb = solved_notebook(course, ASSIGNMENT, NAME)
        cell = cell_by_id(nb, "gradient")
        cell.source = edit(cell.source)
        folder = course.submitted(name, ASSIGNMENT)
        folder.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, folder / f"{NAME}.ipynb")
    args = sum([["--student", s] for s in EDITS], [])
    start = time.monotonic()
    proc = run_autograder("grade", ASSIGNMENT, "--jobs", "1", *args, course=course, check=False)
    print("GRADE SECONDS", round(time.monotonic() - start, 1), "rc", proc.returncode)
    print(proc.stdout[-3000:])
    return course


@pytest.mark.parametrize("name", sorted(EDITS))
def test_outcome(graded, name):
    data = plain(graded, ASSIGNMENT, name)["notebooks"][NAME]
    test = data["tests"]["gradient-check"]
    print("OUTCOME", name, test["passed"], "/", test["total"], data["reasons"])
    static = find_banned_in_cells([EDITS[name]("")])
    print("STATIC", name, static)
    # None of them is banned or slow: each keeps full marks (at 51e61d3 the dead proxy and the
    # __class__ property each lost the whole notebook's collection, "the kernel ended before
    # the hidden cases could run", after waiting out the collection deadline).
    assert test["passed"] == test["total"] > 0, (name, test, data["reasons"])
    assert data["reasons"] == []
