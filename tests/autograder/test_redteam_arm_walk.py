"""Red-team probes of the guard's arm walk (commit 51e61d3): can a cell hide a banned module?

Each probe runs in a guarded kernel of its own (the cell mutates sys.modules or a
package's namespace first), then the armed grandchild calls a function that uses
the real ``scipy.ndimage`` through a reference kept before the mutation. The
runtime trap must end it with 117, as it does with no mutation (the control).
"""
from __future__ import annotations

import os
import subprocess

import pytest

from autograder.paths import REPO
from tests.autograder import test_kernel_guard as tkg
from tests.autograder.test_kernel_guard import fresh_guarded  # noqa: F401 - the fixture

REV = os.environ.get("CVC_REDTEAM_GUARD_REV")  # e.g. 51e61d3~1, to tell new holes from old ones
if REV:
    tkg.GUARD = subprocess.run(["git", "-C", str(REPO), "show", f"{REV}:autograder/in_kernel/guard.py"],
                               check=True, capture_output=True, text=True).stdout

USES = '''
import numpy as _np
import scipy, scipy.ndimage, sys as _sys, types as _types
_ND = scipy.ndimage
_NDI = scipy.ndimage._nd_image
def uses_ndimage(image, *, levels=256):
    return _ND.uniform_filter(image.astype(float), 3)
def uses_convolve(image, *, levels=256):
    return _ND.convolve(image.astype(float), _np.ones((3, 3)))
def uses_c_directly(image, *, levels=256):
    out = _np.zeros(image.shape, float)
    _NDI.uniform_filter1d(image.astype(float), 3, 0, out, 1, 0.0, 0)
    return out
'''

SETUPS = {
    "control": "",
    "sys-modules-object": "_sys.modules['scipy.ndimage'] = object()",
    "sys-modules-plain-module": "_sys.modules['scipy.ndimage'] = _types.ModuleType('scipy.ndimage')",
    "sys-modules-module-subclass": ("class _M(_types.ModuleType):\n    pass\n"
                                    "_sys.modules['scipy.ndimage'] = _M('scipy.ndimage')"),
    "package-dict-object": "del _sys.modules['scipy.ndimage']\nscipy.ndimage = object()",
    "package-dict-removed": "del _sys.modules['scipy.ndimage']\ndel scipy.ndimage",
    "sys-modules-top-object": "_sys.modules['scipy'] = object()",
}


@pytest.mark.parametrize("setup", sorted(SETUPS))
def test_a_hidden_banned_module_still_ends_the_case(fresh_guarded, setup):
    out = fresh_guarded.run(USES + "\n" + SETUPS[setup])
    assert "ERROR" not in out, out
    banned = ["scipy.ndimage"] if REV else ["scipy.ndimage", "scipy.signal"]  # the old walk imported scipy.signal
    status, _ = tkg.collect(fresh_guarded, "uses_ndimage", banned)
    assert status == 117, setup


def test_a_banned_function_hidden_under_its_own_name_in_sys_modules(fresh_guarded):
    # The walk looks every prefix up in sys.modules first, the function's own name too.
    out = fresh_guarded.run(USES + "\n_sys.modules['scipy.ndimage.convolve'] = object()")
    assert "ERROR" not in out, out
    status, _ = tkg.collect(fresh_guarded, "uses_convolve", ["scipy.ndimage.convolve"])
    assert status == 117


def test_no_student_code_runs_while_the_trap_is_armed(fresh_guarded):
    # An object in sys.modules under a banned name: the walk looked ``_implementation`` up on it
    # in the collector, before the trap was set (and, in the box, after the hidden inputs came).
    marker = fresh_guarded.root / "ran-unarmed"
    out = fresh_guarded.run(USES + f'''
class _Evil:
    @property
    def _implementation(self):
        with open({str(marker)!r}, "w") as f:
            f.write("profile=%r pid=%d" % (_sys.getprofile(), __import__("os").getpid()))
        return None
_sys.modules['scipy.ndimage'] = _Evil()
''')
    assert "ERROR" not in out, out
    tkg.collect(fresh_guarded, "honest", ["scipy.ndimage"])
    assert not marker.exists(), marker.read_text()


def test_no_student_code_runs_through_a_key_with_a_str_hash(fresh_guarded):
    # A key of the student's in sys.modules with the banned name's hash: looking the name
    # up there calls its __eq__ in the collector, before the trap is set.
    marker = fresh_guarded.root / "eq-ran-unarmed"
    out = fresh_guarded.run(USES + f'''
class _Key:
    def __hash__(self):
        return hash("skimage")
    def __eq__(self, other):
        with open({str(marker)!r}, "w") as f:
            f.write("profile=%r pid=%d" % (_sys.getprofile(), __import__("os").getpid()))
        return False
_sys.modules.pop("skimage", None)
_sys.modules[_Key()] = None
''')
    assert "ERROR" not in out, out
    tkg.collect(fresh_guarded, "honest", ["skimage"])
    assert not marker.exists(), marker.read_text()
