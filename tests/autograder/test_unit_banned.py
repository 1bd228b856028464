"""More of ``grading.banned`` in process: cases ``test_banned.py`` does not cover, one per test."""
from __future__ import annotations

from autograder.grading.banned import find_banned, find_banned_in_cells

HIST = ["np.histogram", "numpy.histogram", "skimage", "cv2"]
BOTH = ["uses np.histogram (banned in this exercise)", "uses numpy.histogram (banned in this exercise)"]


# -- banned -------------------------------------------------------------------------------

def test_the_full_module_name_matches_a_ban_written_with_np():
    assert find_banned("import numpy\nnumpy.histogram(x)", ["np.histogram"]) == [
        "uses np.histogram (banned in this exercise)"]


def test_a_walrus_alias_of_numpy():
    assert find_banned("import numpy as np\n(n := np)\nn.histogram(x)", HIST) == BOTH


def test_getattr_with_a_constant_banned_name():
    assert find_banned("import numpy as np\ngetattr(np, 'histogram')(x)", HIST) == BOTH


def test_a_reference_without_a_call_is_a_use():
    assert find_banned("import numpy as np\nh = np.histogram", HIST) == BOTH


def test_from_import_of_the_banned_function():
    assert find_banned("from numpy import histogram", HIST) == BOTH


def test_a_submodule_of_a_banned_package():
    assert find_banned("from skimage.exposure import equalize_hist", HIST) == ["uses skimage (banned in this exercise)"]


def test_a_submodule_of_a_banned_package_under_an_alias():
    assert find_banned("import skimage.exposure as ex\nex.equalize_hist(x)", HIST) == [
        "uses skimage (banned in this exercise)"]


def test_a_method_named_like_the_banned_function():
    # ``self.histogram`` may be anything: an attribute of that name is refused.
    assert find_banned("class A:\n    def f(self, x):\n        return self.histogram(x)", HIST) == BOTH


def test_os_symlink_from_import():
    assert find_banned("from os import symlink") == ["uses os.symlink (never allowed in a solution)"]


def test_os_chdir():
    assert find_banned("import os\nos.chdir('/')") == ["uses os.chdir (never allowed in a solution)"]


def test_a_source_that_does_not_parse_says_so_with_its_line():
    assert find_banned("x = 1\ny = (") == ["does not parse: '(' was never closed (line 2)"]


def test_cells_share_one_namespace_whatever_their_order():
    assert find_banned_in_cells(["n.histogram(x)", "import numpy as n"], HIST) == BOTH


# -- allowed ------------------------------------------------------------------------------

def test_a_name_banned_elsewhere_is_allowed_when_this_exercise_does_not_ban_it():
    assert find_banned_in_cells(["import numpy as np", "np.histogram([1])"], []) == []


def test_a_longer_name_starting_with_the_banned_one():
    assert find_banned("import numpy as np\nnp.histogram2d(x, y)\nfrom numpy import histogram_bin_edges", HIST) == []


def test_allow_pickle_false_is_fine():
    assert find_banned("import numpy as np\nnp.load('f.npy', allow_pickle=False)", HIST) == []


def test_a_standard_library_attribute_named_like_the_banned_function():
    # Only non-stdlib objects can hide numpy's function under its bare name.
    assert find_banned("import math\nmath.histogram(x)", HIST) == []


def test_a_module_whose_name_starts_like_a_banned_one():
    assert find_banned("import cv2x\nimport skimagery", HIST) == []


def test_numpy_functions_outside_the_ban():
    assert find_banned("import numpy as np\nc = np.bincount(x)\nw = np.lib.stride_tricks.sliding_window_view(x, 3)",
                       HIST) == []


def test_get_ipython_from_ipython():
    assert find_banned("from IPython import get_ipython") == []
