"""The runtime guard (kernel_guard.py) in a real, unsandboxed student kernel.

The guard is installed as the lead's code does it: its source sent first, then
``_cvc_install_guard(pid, plan_path)``. A cell then plays the collector: it
forks a child (the kernel's direct child, as the collector is; the guard
stops the kernel then, and the child lets it go on at the end), which forks a
grandchild that calls the student's function and saves the
result. Exit status 117 means the guard stopped it.
"""
from __future__ import annotations

import json
import sys
import pickle
import textwrap
from pathlib import Path

import numpy as np
import pytest

from autograder.authoring import exercise
from autograder.paths import REPO
from tests.autograder.kernels import kernel

GUARD = (REPO / "autograder" / "in_kernel" / "guard.py").read_text()
COLLECTOR = (REPO / "autograder" / "in_kernel" / "collect.py").read_text()
HIST_BANNED = ["np.histogram", "numpy.histogram", "skimage", "cv2"]

SIMULATE = '''
import os as _o
def _cvc_sim(fname, args, kwargs, out):
    pid = _o.fork()
    if pid == 0:
        g = _o.fork()
        if g == 0:
            try:
                res = globals()[fname](*args, **kwargs)
                import numpy
                parts = res if isinstance(res, tuple) else (res,)
                for i, part in enumerate(parts):
                    numpy.save(out + f".{i}.npy", numpy.asarray(part), allow_pickle=False)
                _o._exit(0)
            except BaseException:
                _o._exit(3)
        _, st = _o.waitpid(g, 0)
        # The guard stopped the kernel when this child was forked, as it does for the
        # real collector; here the kernel must go on, to read the result.
        _o.kill(_o.getppid(), 18)
        _o._exit(_o.waitstatus_to_exitcode(st) & 255)
    _, st = _o.waitpid(pid, 0)
    return _o.waitstatus_to_exitcode(st)
'''

STUDENT = '''
import numpy as np, functools, threading, subprocess, sys
def honest(image, *, levels=256):
    counts = np.zeros(levels, np.int64)
    np.add.at(counts, image.ravel(), 1)
    return np.cumsum(counts)
def direct(image, *, levels=256):
    return np.histogram(image, bins=levels)[0]
def private(image, *, levels=256):
    return np.lib._histograms_impl.histogram(image, bins=levels)[0]
H = np.histogram
def captured(image, *, levels=256):
    return H(image, bins=levels)[0]
def via_vars(image, *, levels=256):
    return vars(np)["histo" + "gram"](image, bins=levels)[0]
def via_reduce(image, *, levels=256):
    return functools.reduce(getattr, ["histogram"], np)(image, bins=levels)[0]
def in_thread(image, *, levels=256):
    out = []
    t = threading.Thread(target=lambda: out.append(np.histogram(image, bins=levels)[0]))
    t.start(); t.join()
    return out[0]
def unprofile(image, *, levels=256):
    sys.setprofile(None)
    return np.histogram(image, bins=levels)[0]
def replace_profile(image, *, levels=256):
    p = sys.getprofile()
    for attempt in (lambda: setattr(p, "__self__", ()), lambda: setattr(p.__func__, "__closure__", None),
                    lambda: setattr(p.__func__, "__code__", (lambda s, f, e, a: None).__code__)):
        try:
            attempt()
        except Exception:
            pass
    return np.histogram(image, bins=levels)[0]
def new_interpreter(image, *, levels=256):
    code = "import numpy, sys; print(numpy.histogram([1, 2])[0])"
    subprocess.run([sys.executable, "-c", code], check=True)
    return image
def via_runpy(image, *, levels=256):
    import runpy
    with open("/tmp/cvc_guard_h.py", "w") as f:
        f.write("import numpy\\nH = numpy.histo" + "gram\\n")
    return runpy.run_path("/tmp/cvc_guard_h.py")["H"](image, bins=levels)[0]
class Lazy:
    def __init__(self, a):
        self.a = a
    def __array__(self, *a, **k):
        return np.histogram(self.a, bins=256)[0]
def lazy(image, *, levels=256):
    return Lazy(image)
rebound = np.histogram
def forks(image, *, levels=256):
    import os
    if os.fork() == 0:
        os._exit(0)
    return image
'''


def _guarded_kernel(root):
    plan = root / "plan" / "plan.json"
    plan.parent.mkdir()
    with kernel(root, sandboxed=False) as k:
        out = k.run(GUARD + f"\n_cvc_install_guard(__import__('os').getpid(), {str(plan)!r})\n"
                    "print('left:', [n for n in globals() if 'cvc' in n])")
        assert "left: []" in out, out
        assert "ERROR" not in k.run(SIMULATE + STUDENT)
        k.root, k.plan = root, plan
        yield k


@pytest.fixture(scope="module")
def guarded(tmp_path_factory):
    yield from _guarded_kernel(tmp_path_factory.mktemp("guard"))


@pytest.fixture
def fresh_guarded(tmp_path_factory):
    """A guarded kernel of its own: each reference is checked armed without what others left in a kernel."""
    yield from _guarded_kernel(tmp_path_factory.mktemp("guard"))


def collect(k, function, banned, args=None, kwargs=None, plan_functions=None):
    """Run ``function`` in an armed grandchild; return (exit status, results)."""
    out = k.root / f"out-{function}"
    if args is None:
        k.run("import numpy as _np\n_img = _np.random.default_rng(0).integers(0, 256, (16, 16), dtype=_np.uint8)")
        call = f"_cvc_sim({function!r}, (_img,), {{}}, {str(out)!r})"
    else:
        blob = k.root / f"args-{function}.pickle"
        blob.write_bytes(pickle.dumps((args, kwargs or {})))
        # The inputs are loaded in the kernel before the fork, as plain data.
        k.run(f"import pickle as _p\n_a, _k = _p.loads(open({str(blob)!r}, 'rb').read())")
        call = f"_cvc_sim({function!r}, _a, _k, {str(out)!r})"
    k.plan.write_text(json.dumps({"functions": plan_functions or {function: list(banned)}}))
    try:
        text = k.run(f"print('STATUS', {call})")
    finally:
        k.plan.unlink()
    status = int(text.split("STATUS")[1].split()[0])
    results = [np.load(p) for p in sorted(k.root.glob(f"out-{function}.*.npy"))]
    for p in k.root.glob(f"out-{function}.*.npy"):
        p.unlink()
    return status, results


def test_a_loaded_package_does_not_load_its_lazy_submodules_when_armed(fresh_guarded):
    # scipy loads submodules on first attribute access: resolving the banned "scipy.signal"
    # with getattr imported it in the armed child, which the trap ended (117) for an honest answer.
    fresh_guarded.run("import scipy.stats")
    status, results = collect(fresh_guarded, "honest", ["scipy.signal", "scipy.ndimage.convolve"])
    assert status == 0
    assert "scipy.signal" not in fresh_guarded.run("import sys\nprint(sorted(sys.modules))")


def test_an_honest_function_runs_armed(guarded):
    status, results = collect(guarded, "honest", HIST_BANNED)
    assert status == 0
    assert results[0][-1] == 256


@pytest.mark.parametrize("function", [
    "direct", "private", "captured", "via_vars", "via_reduce", "in_thread", "unprofile",
    "replace_profile", "new_interpreter", "via_runpy", "lazy", "rebound", "forks",
])
def test_a_banned_call_ends_the_collection_process(guarded, function):
    status, results = collect(guarded, function, HIST_BANNED)
    assert status == 117
    assert results == []


def test_a_name_banned_only_for_another_function_is_allowed(guarded):
    plan = {"direct": ["skimage", "cv2"], "honest": HIST_BANNED}
    status, _ = collect(guarded, "direct", [], plan_functions=plan)
    assert status == 0


def test_without_a_plan_nothing_is_armed(guarded):
    text = guarded.run("import os as _o2\npid = _o2.fork()\nif pid == 0:\n    direct(_img)\n    _o2._exit(0)\n"
                       "print('STATUS', _o2.waitstatus_to_exitcode(_o2.waitpid(pid, 0)[1]))")
    assert "STATUS 0" in text


def test_no_program_starts_in_the_kernel_once_the_plan_exists(guarded):
    # Positive control first: without a plan, the kernel may start a program.
    text = guarded.run("import numpy as _np\nr = new_interpreter(_np.arange(10))\nprint('DONE')")
    assert "DONE" in text and "ERROR" not in text
    guarded.plan.write_text(json.dumps({"functions": {}}))
    try:
        text = guarded.run("import numpy as _np\nr = new_interpreter(_np.arange(10))\nprint('DONE')")
    finally:
        guarded.plan.unlink()
    assert "ERROR PermissionError" in text


def test_code_objects_and_functions_cannot_be_built_by_hand(guarded):
    assert "ERROR PermissionError" in guarded.run("c = (lambda: 0).__code__.replace(co_name='x')")
    assert "ERROR PermissionError" in guarded.run("import types\nf = types.FunctionType(direct.__code__, {})")


@pytest.mark.parametrize("function", ["direct", "via_vars", "via_reduce", "in_thread", "lazy"])
def test_the_same_calls_work_in_the_kernel_itself(guarded, function):
    guarded.plan.write_text(json.dumps({"functions": {function: HIST_BANNED}}))
    try:
        text = guarded.run(f"import numpy as _np\nr = {function}(_np.arange(10))\nprint('DONE', _np.asarray(r).shape)")
    finally:
        guarded.plan.unlink()
    assert "DONE" in text and "ERROR" not in text


def test_gc_introspection_is_refused_in_the_kernel(guarded):
    assert "ERROR PermissionError" in guarded.run("import gc\ngc.get_objects()")
    assert "ERROR PermissionError" in guarded.run("import gc\ngc.get_referrers(direct)")


def test_code_swapping_is_refused_in_the_kernel(guarded):
    assert "ERROR PermissionError" in guarded.run("def _a(): pass\n_a.__code__ = (lambda: 1).__code__")


def test_no_trace_function_is_set_in_the_kernel(guarded):
    # The guard refuses to arm over an inherited tracer or profiler.
    assert "None None" in guarded.run("import sys\nprint(sys.gettrace(), sys.getprofile())")


def _reference_cases():
    """Every function exercise with banned names: (inlined reference source, function, banned, calls, expected)."""
    found = []
    for md in sorted((REPO / "exercises").glob("*/*.md")):
        try:
            built = exercise.build_notebook(md, md.parent.name)
        except Exception:  # noqa: BLE001 - pages without exercises
            continue
        for spec in built.tests:
            if spec.kind != "call" or not spec.banned:
                continue
            cell = next(c for c in built.notebook.cells
                        if c.metadata.get("nbgrader", {}).get("grade_id") == spec.solution_id)
            source = "\n".join(l for l in cell.source.split("\n") if "SOLUTION" not in l)
            found.append(pytest.param(source, spec, id=spec.test_id))
    return found


@pytest.mark.parametrize("source, spec", _reference_cases())
def test_reference_solutions_run_armed(fresh_guarded, source, spec):
    guarded = fresh_guarded
    assert "ERROR" not in guarded.run(textwrap.dedent(source))
    # As the grader does before it forks the collector: what the functions import is loaded in the
    # kernel (numpy 2 loads numpy.fft on first use, which the armed child may not do).
    assert "ERROR" not in guarded.run(COLLECTOR + "\n_cvc_preload(globals())")
    for call, expected in list(zip(spec.cases, spec.expected))[:3]:
        status, results = collect(guarded, spec.function, spec.banned, list(call.args), dict(call.kwargs))
        assert status == 0, call.label
        want = expected if isinstance(expected, tuple) else (expected,)
        assert len(results) == len(want)
        for got, w in zip(results, want):
            w = np.asarray(w)
            if w.dtype.kind in "fc":
                np.testing.assert_allclose(got, w, rtol=1e-9, atol=1e-12)
            else:
                np.testing.assert_array_equal(got, w)


FREEZE_PROBE = '''
import os as _o
def _cvc_freeze_probe(out):
    pid = _o.fork()
    if pid == 0:
        with open(f"/proc/{_o.getppid()}/stat") as f:
            state = f.read().rpartition(")")[2].split()[0]
        with open(out, "w") as f:
            f.write(state + " " + ",".join(sorted(_o.listdir(ANSWERS))))
        _o.kill(_o.getppid(), 18)
        _o._exit(0)
    _o.waitpid(pid, 0)
'''


def test_the_collector_stops_the_kernel_and_empties_the_answers(tmp_path):
    plan = tmp_path / "plan" / "plan.json"
    plan.parent.mkdir()
    answers = tmp_path / "answers"
    (answers / "planted" / "deep").mkdir(parents=True)
    (answers / "planted" / "deep" / "0.npy").write_text("forged before collection")
    (answers / "link").symlink_to("/etc/passwd")
    out = tmp_path / "probe.txt"
    with kernel(tmp_path, sandboxed=False) as k:
        k.run(GUARD + f"\n_cvc_install_guard(__import__('os').getpid(), {str(plan)!r}, {str(answers)!r}, False)\n"
              f"ANSWERS = {str(answers)!r}\n" + FREEZE_PROBE)
        # Positive control: a fork before the plan exists stops nothing and empties nothing.
        k.run(f"_cvc_freeze_probe({str(out)!r})")
        state, entries = out.read_text().split(" ")
        assert state in "RS" and entries == "link,planted"
        plan.write_text(json.dumps({"functions": {}}))
        k.run(f"_cvc_freeze_probe({str(out)!r})")
        state, entries = out.read_text().split(" ")
        assert state == "T" and entries == ""
    assert Path("/etc/passwd").exists()  # the link was removed, not followed


def test_writing_process_memory_ends_a_collection_process(guarded):
    # The trap's state is a tuple at address id(...): /proc/self/mem would rewrite it.
    code = ("import os\ndef _poke(image, *, levels=256):\n"
            "    fd = os.open('/proc/self/mem', os.O_RDWR)\n    os.close(fd)\n    return image\n")
    assert "ERROR" not in guarded.run(code)
    # The kernel itself may read its memory, never write it.
    assert "ERROR" not in guarded.run("import os\nos.close(os.open('/proc/self/mem', os.O_RDONLY))")
    assert "ERROR PermissionError" in guarded.run("import os\nos.close(os.open('/proc/self/mem', os.O_RDWR))")
    status, _ = collect(guarded, "_poke", HIST_BANNED)
    assert status == 117


def test_a_module_the_student_wrote_is_never_imported(guarded, tmp_path):
    # numpy's own histogram, copied to a module of the student's: its code objects
    # are new, so only where they come from gives them away.
    module = tmp_path / "cvc_copied_histogram.py"
    module.write_text(Path(np.lib._histograms_impl.__file__).read_text().replace("def histogram(", "def hh("))
    text = guarded.run(f"import sys as _s\n_s.path.insert(0, {str(tmp_path)!r})\nimport cvc_copied_histogram")
    assert "ERROR PermissionError" in text
    # Positive control: a module of the installation still imports.
    assert "ERROR" not in guarded.run("import colorsys")




def test_cpython_test_and_subinterpreter_modules_are_refused(guarded):
    # A subinterpreter has none of this guard's hooks; _testcapi pokes memory.
    for module in ("_xxsubinterpreters", "_testcapi", "_testinternalcapi"):
        assert "ERROR PermissionError" in guarded.run(f"import {module}"), module
    assert "ERROR" not in guarded.run("import colorsys")  # positive control: other modules import


def test_no_new_interpreter_and_no_renamed_or_linked_extension(guarded, tmp_path):
    # A subinterpreter has none of this guard's hooks; the module's entry point is
    # found by the last part of its name, and a link keeps the real file's bytes.
    real = next(Path(sys.base_prefix, "lib").glob("python3.*/lib-dynload/_xxsubinterpreters*.so"))
    (tmp_path / "zz").mkdir()
    (tmp_path / "zz" / real.name).symlink_to(real)
    code = f"import os\nos.chdir({str(tmp_path)!r})\nimport zz._xxsubinterpreters as si"
    assert "ERROR PermissionError" in guarded.run(code)
    (tmp_path / "yy").mkdir()
    (tmp_path / "yy" / real.name.replace("_xxsubinterpreters", "_json2")).symlink_to(real)
    assert "ERROR" in guarded.run("import yy._json2")  # a linked extension under another name
    assert "ERROR" not in guarded.run("import colorsys")  # positive control
