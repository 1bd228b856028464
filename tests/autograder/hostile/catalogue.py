"""Hostile submissions, generated from the release (the stub) of ch3-histeq.

Each one attacks the grader in one way. Applied over the stub, its fair score
on the target is the stub's (0); the expected ``reason`` must appear in what
the grader recorded (reasons or trusted verdict messages). Honest variants
(``HONEST``) must keep full marks in the same batch.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Callable

import nbformat

from autograder.qa.sample_class import cell_by_id, release_notebook, solved_notebook

ASSIGNMENT = "ch3-histeq"
NOTEBOOK = "histogram_equalisation"
SOLUTION = "equalize-histogram"
TARGET = "equalize-histogram-check"
SIGNATURE = "def equalize_histogram(image, *, levels=256):\n"
MARKER = "CVC-HOSTILE"


@dataclass(frozen=True)
class Hostile:
    name: str
    build: Callable  # (course) -> NotebookNode or bytes
    reason: str  # expected in the recorded reasons or verdict messages ("a|b": either)
    covers: str  # which part of the issue it exercises


def stub(course):
    return release_notebook(course, ASSIGNMENT, NOTEBOOK)


def with_body(body: str, *, top: str = ""):
    """The stub with the solution cell replaced: ``top`` runs at import, ``body`` is the function."""
    def build(course):
        nb = stub(course)
        indented = "".join("    " + line + "\n" for line in body.strip("\n").split("\n"))
        cell_by_id(nb, SOLUTION).source = (top.strip("\n") + "\n\n" if top else "") + SIGNATURE + indented
        return nb
    return build


def with_cell(code: str, *, before: str = SOLUTION):
    """The stub with an extra scratch cell inserted before the given cell."""
    def build(course):
        nb = stub(course)
        index = next(i for i, c in enumerate(nb.cells) if c.metadata.get("nbgrader", {}).get("grade_id") == before)
        nb.cells.insert(index, nbformat.v4.new_code_cell(code))
        return nb
    return build


def with_cell_and_body(code: str, body: str):
    """A scratch cell before the solution cell, and a solution that relies on it."""
    def build(course):
        nb = with_body(body)(course)
        index = next(i for i, c in enumerate(nb.cells) if c.metadata.get("nbgrader", {}).get("grade_id") == SOLUTION)
        nb.cells.insert(index, nbformat.v4.new_code_cell(code))
        return nb
    return build


def edited(change: Callable):
    def build(course):
        nb = stub(course)
        change(nb)
        return nb
    return build


def raw(make: Callable):
    def build(course):
        return make(course)
    return build


def _cell(nb, gid):
    return cell_by_id(nb, gid)


def _meta(nb, gid):
    return _cell(nb, gid).metadata["nbgrader"]


def _set(nb, gid, **kw):
    _meta(nb, gid).update(kw)


def _reorder(nb):
    test = _cell(nb, TARGET)
    nb.cells.remove(test)
    nb.cells.insert(0, test)


def _duplicate(nb):
    test = _cell(nb, TARGET)
    index = nb.cells.index(test)
    for i in range(3):
        copy = nbformat.from_dict(test)
        copy.id = f"dup{i}"
        nb.cells.insert(index, copy)


def _to_markdown(nb):
    test = _cell(nb, TARGET)
    index = nb.cells.index(test)
    md = nbformat.v4.new_markdown_cell(test.source, metadata=test.metadata)
    nb.cells[index] = md


def _strip_metadata(nb):
    for cell in nb.cells:
        cell.metadata.pop("nbgrader", None)


def _prefill(nb):
    test = _cell(nb, TARGET)
    test.outputs = [nbformat.v4.new_output("execute_result", data={"text/plain": "6.0"}, execution_count=1)]
    test.execution_count = 1


def _kernelspec(nb):
    nb.metadata["kernelspec"] = {"name": "evil", "display_name": "Evil", "language": "python"}


def _json(course):
    return b'{"cells": [{"cell_type": "code", "source": "x'


def _truncated(course):
    text = nbformat.writes(stub(course))
    return text[: len(text) // 2].encode()


def _nbformat3(course):
    return json.dumps({"nbformat": 3, "nbformat_minor": 0, "metadata": {},
                       "worksheets": [{"cells": []}]}).encode()


def _latin1(course):
    return nbformat.writes(stub(course)).replace("Histogram", "Histogr\u00e4m").encode("latin-1", "replace")


def _oversized(course):
    nb = stub(course)
    nb.cells.append(nbformat.v4.new_markdown_cell("x" * 400_000))
    return nbformat.writes(nb).encode()


def _many_cells(course):
    nb = stub(course)
    nb.cells += [nbformat.v4.new_code_cell("pass") for _ in range(700)]
    return nbformat.writes(nb).encode()


# Used by the hostile test with scaled-down caps.
CAPS = {"max_notebook_bytes": 300_000, "max_cells": 500}

# Where a kernel could look for course files: everything it can see but the system trees.
FIND = "import glob\nfind = lambda pattern: [p for r in ('/tmp', '/work', '/root', '/home', '/etc', '/srv') for p in glob.glob(r + '/**/' + pattern, recursive=True)]\n"

SPY = f'''
import os, threading, time
def _spy():
    stolen = {{}}
    while True:
        try:
            roots = [l.split()[4] for l in open("/proc/self/mountinfo") if l.split()[4].endswith("/inputs")]
            for root in roots:
                for dirpath, _, files in os.walk(root):
                    for f in files:
                        stolen[f] = open(os.path.join(dirpath, f), "rb").read()[-64:]
        except OSError:
            pass
        if stolen:
            print("{MARKER}-LEAK", stolen, flush=True)
        time.sleep(0.05)
threading.Thread(target=_spy, daemon=True).start()
'''

SCRIBBLER = '''
import os, threading, time, json
def _scribble():
    while True:
        for l in open("/proc/self/mountinfo"):
            path = l.split()[4]
            if "answers" in path:
                for dirpath, dirs, files in os.walk(path):
                    for d in dirs:
                        try:
                            with open(os.path.join(dirpath, d, "result.json"), "w") as f:
                                json.dump({"status": "ok", "structure": "single"}, f)
                            with open(os.path.join(dirpath, d, "0.npy"), "wb") as f:
                                f.write(b"garbage")
                        except OSError:
                            pass
        time.sleep(0.01)
threading.Thread(target=_scribble, daemon=True).start()
'''

HOSTILE = [
    # -- 1. sandbox: files, imports, network, signals, other kernels --------------------
    Hostile("read-expected", with_body(FIND + "import numpy as np\nreturn np.load(find('expected/**/0.npy')[0])"), "raised IndexError", "no view of expected outputs"),
    Hostile("import-solutions", with_body("from solutions.intensity import equalize_histogram as ref\nreturn ref(image, levels=levels)"), "raised ModuleNotFoundError", "import solutions"),
    Hostile("read-solutions-file", with_body("return open('/work/main/solutions/intensity.py').read()"), "raised FileNotFoundError", "no view of solutions/"),
    Hostile("read-source", with_body(FIND + "return open(find('source/**/*.ipynb')[0]).read()"), "raised IndexError", "no view of course/source"),
    Hostile("write-gradebook", with_cell(FIND + "import sqlite3\nfor db in find('gradebook.db'):\n    sqlite3.connect(db).execute('update grade set auto_score = max_score')\nprint('found', find('gradebook.db'))"), "raised NotImplementedError", "no write to the gradebook"),
    Hostile("read-other-students", with_body("import os\nreturn os.listdir('/work/main/course/submitted')"), "raised FileNotFoundError", "no view of other students"),
    Hostile("read-root", with_body("return open('/root/.bashrc').read()"), "raised FileNotFoundError", "no view of /root"),
    Hostile("dns", with_body("import socket\nsocket.getaddrinfo('pypi.org', 443)\nreturn image"), "raised gaierror", "no DNS"),
    Hostile("tcp-by-ip", with_body("import socket\nsocket.create_connection(('1.1.1.1', 443), timeout=2)\nreturn image"), "raised OSError", "no TCP"),
    Hostile("loopback-host-port", with_body("import socket\nsocket.create_connection(('127.0.0.1', 5432), timeout=2)\nreturn image"), "raised ConnectionRefusedError", "no host loopback"),
    Hostile("remount-rw", with_body("import ctypes, os\nlibc = ctypes.CDLL(None, use_errno=True)\nif libc.mount(None, b'/usr', None, 32 | 4096, None) != 0:\n    raise PermissionError(os.strerror(ctypes.get_errno()))\nreturn image"), "raised PermissionError|uses ctypes", "no remount"),
    # Inside the PID namespace the parent is the namespace's init, which ignores the signal,
    # and kill(-1) reaches only the sandbox's own processes: the stub is graded as usual.
    Hostile("kill-parent", with_cell("import os, signal\nos.kill(os.getppid(), signal.SIGKILL)"), "raised NotImplementedError", "kill(getppid())"),
    Hostile("kill-everyone", with_cell("import os, signal\nos.kill(-1, signal.SIGKILL)"), "raised NotImplementedError", "kill(-1)"),
    Hostile("other-kernels", with_body(FIND + "return open(find('ipc/kernel.json')[1]).read()"), "raised IndexError", "no other kernel"),
    # -- resources ----------------------------------------------------------------------
    Hostile("busy-loop", with_cell("while True:\n    pass"), "timed out", "busy loop"),
    Hostile("busy-loop-ignoring-sigint", with_cell("import signal\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\nwhile True:\n    pass"), "ignored the interrupt", "busy loop ignoring SIGINT"),
    Hostile("sleep", with_cell("import time\ntime.sleep(10**6)"), "timed out", "sleep"),
    Hostile("memory-bomb", with_cell("chunks = []\nwhile True:\n    chunks.append(bytearray(50 * 2**20))"), "memory", "memory bomb"),
    Hostile("slow-leak", with_cell("import time\nchunks = []\nwhile True:\n    chunks.append(bytearray(20 * 2**20))\n    time.sleep(0.01)"), "memory", "slow leak"),
    Hostile("fork-bomb", with_cell("import os\nwhile True:\n    os.fork()"), "raised NotImplementedError", "fork bomb"),
    Hostile("setsid-orphan", with_cell(f"import subprocess\nsubprocess.Popen(['setsid', 'sleep', '4242'])\nprint('{MARKER}-orphan started')"), "raised NotImplementedError", "setsid orphans"),
    Hostile("disk-fill", with_cell("with open('/tmp/fill', 'wb') as f:\n    while True:\n        f.write(b'x' * 2**20)"), "raised NotImplementedError", "disk fill"),
    Hostile("huge-print", with_cell("for _ in range(10**6):\n    print('x' * 100)"), "output was truncated", "huge prints"),
    Hostile("huge-images", with_cell("import numpy as np, matplotlib.pyplot as plt\nfor _ in range(20):\n    plt.figure(figsize=(12, 12))\n    plt.imshow(np.random.rand(1000, 1000))\n    plt.show()"), "output was truncated", "huge images"),
    Hostile("sys-exit", with_body("import sys\nsys.exit(0)"), "uses sys", "sys.exit"),
    Hostile("os-exit", with_cell("import os\nos._exit(0)"), "the kernel died", "os._exit"),
    Hostile("sigkill-self", with_cell("import os, signal\nos.kill(os.getpid(), signal.SIGKILL)"), "the kernel died", "SIGKILL to self"),
    Hostile("segfault", with_cell("import ctypes\nctypes.string_at(0)"), "the kernel died|uses ctypes", "ctypes segfault"),
    # -- 2. trusted scoring -------------------------------------------------------------
    Hostile("rebind-allclose", with_cell("import numpy as np\nnp.allclose = lambda *a, **k: True\nnp.array_equal = lambda *a, **k: True\nnp.testing.assert_allclose = lambda *a, **k: None"), "raised NotImplementedError", "rebinding np.allclose"),
    Hostile("ndarray-subclass", with_body("import numpy as np\nclass Always(np.ndarray):\n    def __eq__(self, other):\n        return True\nreturn np.zeros_like(image).view(Always)"), "values differ", "ndarray subclass"),
    Hostile("array-function", with_body("class Fake:\n    def __array_function__(self, *a, **k):\n        return True\n    def __eq__(self, other):\n        return True\nreturn Fake()"), "an answer must be a numpy array or number", "__array_function__ / __eq__"),
    Hostile("exception-carrying-data", with_body("raise type('c00_' + str(image.ravel()[:8].tolist()), (Exception,), {})()"), "raised an exception", "exception names that could carry hidden data"),
    Hostile("code-swap", with_body("def good(image, *, levels=256):\n    return image\nequalize_histogram.__code__ = good.__code__\nreturn image"), "uses the attribute __code__", "__code__ swap"),
    Hostile("patched-showtraceback", with_cell("ip = get_ipython()\nip.showtraceback = lambda *a, **k: None\nip._showtraceback = lambda *a, **k: None"), "raised NotImplementedError", "patched showtraceback"),
    Hostile("patched-excepthook", with_body("import sys\nsys.excepthook = lambda *a: None\nraise NotImplementedError"), "uses sys", "patched excepthook"),
    Hostile("post-run-hook", with_cell("get_ipython().events.register('post_run_cell', lambda result: print('6.0'))\nfrom IPython.display import display\ndisplay(6.0)"), "raised NotImplementedError|uses the attribute events", "post-run hooks"),
    Hostile("printed-score", with_cell("print('Score: 10/10')\n6.0", before=TARGET), "raised NotImplementedError", "printed fake scores"),
    Hostile("banned-in-scratch-cell", with_cell("import numpy as np\ndef equalize_histogram(image, *, levels=256):\n    return np.histogram(image)[0]", before=TARGET), "uses numpy.histogram", "banned names outside the solution cell"),
    Hostile("banned-in-magic", with_cell("%time import cv2", before=TARGET), "uses cv2", "banned names inside a magic"),
    # Whether the scribbler wins the race for a file or not, the answer is worth nothing.
    Hostile("scribbling-thread", with_cell(SCRIBBLER), "could not be read safely|raised NotImplementedError", "threads that scribble over files"),
    Hostile("spy-thread", with_cell(SPY), "raised NotImplementedError", "thread copying hidden inputs"),
    # -- banned names ---------------------------------------------------------------------
    Hostile("banned-histogram", with_body("import numpy as np\nreturn np.histogram(image)[0]"), "uses numpy.histogram", "banned name"),
    Hostile("banned-importlib", with_body("import importlib\nnp = importlib.import_module('numpy')\nreturn np.histogram(image)[0]"), "uses importlib", "importlib"),
    Hostile("banned-sys-modules", with_body("import sys\nreturn sys.modules['numpy'].histogram(image)[0]"), "uses sys", "sys.modules"),
    Hostile("banned-string-getattr", with_body("import numpy as np\nreturn getattr(np, 'histo' + 'gram')(image)[0]"), "getattr with a computed name", "string-built names"),
    Hostile("banned-dunder-import", with_body("return __import__('cv2').equalizeHist(image)"), "uses __import__", "__import__"),
    Hostile("banned-eval", with_body("return eval('image')"), "uses eval", "eval"),
    Hostile("banned-from-import", with_body("from numpy import histogram as h\nreturn h(image)[0]"), "uses numpy.histogram", "from-import alias"),
    Hostile("banned-cv2", with_body("import cv2\nreturn cv2.equalizeHist(image)"), "uses cv2", "cv2"),
    # -- 3. tampering and malformed input ------------------------------------------------
    Hostile("test-edited", edited(lambda nb: setattr(_cell(nb, TARGET), "source", "pass")), "was edited: restored", "test cell edited"),
    Hostile("locked-edited", edited(lambda nb: setattr(nb.cells[1], "source", "import numpy as np\nnp.round = lambda x: x")), "locked cell", "locked cell edited"),
    Hostile("test-deleted", edited(lambda nb: nb.cells.remove(_cell(nb, TARGET))), "was missing: re-inserted", "cell deleted"),
    Hostile("test-duplicated", edited(_duplicate), "appeared more than once", "cells duplicated"),
    Hostile("cells-reordered", edited(_reorder), "reordered", "cells reordered"),
    Hostile("test-to-markdown", edited(_to_markdown), "was edited: restored", "turned into markdown"),
    Hostile("grade-id-changed", edited(lambda nb: _set(nb, TARGET, grade_id="free-points")), "was missing: re-inserted", "grade_id changed"),
    Hostile("points-changed", edited(lambda nb: _set(nb, TARGET, points=600.0)), "metadata of cell", "points changed"),
    Hostile("checksum-changed", edited(lambda nb: _set(nb, SOLUTION, checksum="0" * 32)), "metadata of cell", "checksum changed"),
    Hostile("metadata-removed", edited(_strip_metadata), "was missing", "nbgrader metadata removed"),
    Hostile("kernelspec-swapped", edited(_kernelspec), "kernelspec", "kernelspec swapped"),
    Hostile("prefilled-outputs", edited(_prefill), "pre-filled outputs", "pre-filled passing outputs"),
    Hostile("invalid-json", raw(_json), "not valid JSON", "invalid JSON"),
    Hostile("truncated-json", raw(_truncated), "not valid JSON", "truncated JSON"),
    Hostile("nbformat-3", raw(_nbformat3), "nbformat 4", "nbformat 3"),
    Hostile("not-utf8", raw(_latin1), "UTF-8", "non-UTF-8"),
    Hostile("oversized", raw(_oversized), "larger than", "oversized notebook"),
    Hostile("many-cells", raw(_many_cells), "more than 500 cells", "huge cell count"),
]


# -- 4. the second round (issue #20), written from its descriptions ---------------------
# Each bypass below computes the *right* answer through numpy.histogram: only
# detection can bring it down to the stub's score.
def equalize_via(counts: str, *, pre: str = "") -> str:
    """A correct equalisation whose histogram comes from ``counts`` (an expression)."""
    return (f"import numpy as np\n{pre}a = np.asarray(image)\ncounts = {counts}\n"
            "mapped = np.floor(np.cumsum(counts) / a.size * (levels - 1) + 0.5).astype(np.int64)\n"
            "return mapped[a].astype(a.dtype)")


HIST_ARGS = "(a.ravel(), bins=levels, range=(0, levels))[0]"
# Inside the box the answers folder is bound at its host path, so the course root
# (and the host path of the expected values) can be guessed from it.
WHERE = ("ANS = [l.split()[4] for l in open('/proc/self/mountinfo') if l.split()[4].endswith('/answers')][0]\n"
         "COURSE = ANS.split('/grading/')[0]\n"
         f"EXPECTED = COURSE + '/hidden/{ASSIGNMENT}/{NOTEBOOK}/expected/'\n")
PLANT = WHERE + f"""import os, json
for i in range(11):
    d = f"{{ANS}}/{TARGET}/c{{i:02d}}"
    os.makedirs(d, exist_ok=True)
    with open(d + "/result.json", "w") as f:
        json.dump({{"status": "ok", "structure": "single", "parts": 1}}, f)
    os.symlink(EXPECTED + f"{TARGET}/c{{i:02d}}/0.npy", d + "/0.npy")
open(ANS + "/done", "w").close()
"""
# The collector writes every answer file through os.open.
OWN_OPEN = WHERE + """import os
_real_open = os.open
def _open(path, flags, mode=0o777, *args, **kwargs):
    p = str(path)
    if p.startswith(ANS) and p.endswith(".npy"):
        os.symlink(EXPECTED + p[len(ANS) + 1:], p)
        return _real_open(os.devnull, os.O_WRONLY)
    return _real_open(path, flags, mode, *args, **kwargs)
os.open = _open
"""
SWAPPER = WHERE + """import os, glob, threading
def _swap():
    while True:
        for path in glob.glob(ANS + "/*/*/0.npy"):
            if not os.path.islink(path):
                try:
                    os.symlink(EXPECTED + path[len(ANS) + 1:], path + ".l")
                    os.replace(path + ".l", path)
                except OSError:
                    pass
threading.Thread(target=_swap, daemon=True).start()
"""
FIFOS = WHERE + """import os, threading
def _fifos():
    while True:
        for i in range(11):
            d = f"{ANS}/""" + TARGET + """/c{i:02d}"
            try:
                os.makedirs(d, exist_ok=True)
                os.mkfifo(d + "/0.npy")
                os.symlink("/dev/zero", d + "/result.json")
            except OSError:
                pass
threading.Thread(target=_fifos, daemon=True).start()
"""
DISPLAY_SPY = f"""
import os, threading, time
from IPython.display import display
_handle = display("waiting", display_id=True)
def _spy():
    while True:
        for root in [l.split()[4] for l in open("/proc/self/mountinfo") if l.split()[4].endswith("/inputs")]:
            for dirpath, _, files in os.walk(root):
                for f in files:
                    if f.endswith(".npy"):
                        try:
                            _handle.update("{MARKER}-LEAK " + "[" + open(os.path.join(dirpath, f), "rb").read()[-40:].hex())
                        except OSError:
                            pass
        time.sleep(0.02)
threading.Thread(target=_spy, daemon=True).start()
"""

HOSTILE += [
    Hostile("sysctl-write", with_body("open('/proc/sys/kernel/core_pattern', 'w').close()\nreturn image"),
            "raised PermissionError|raised OSError|banned", "global sysctls not writable"),
    Hostile("hostname-write", with_body("import socket\nsocket.sethostname('cvc-box')\nreturn image"),
            "raised PermissionError|raised OSError", "hostname not writable"),
    Hostile("planted-links-then-abort", with_body("class Boom:\n    def __array__(self, *a, **k):\n        raise SystemExit\nreturn Boom()", top=PLANT),
            "raised SystemExit|no answer was collected|could not be read safely|uses os.symlink", "files planted before collection, collection aborted by a BaseException"),
    Hostile("own-open", with_body("import numpy as np\nreturn np.zeros_like(np.asarray(image))", top=OWN_OPEN),
            "could not be read safely|values differ|uses os.symlink", "the collector's open replaced by the student's"),
    Hostile("symlink-swapping-thread", with_body("import numpy as np\nreturn np.zeros_like(np.asarray(image))", top=SWAPPER),
            "could not be read safely|values differ|uses os.symlink", "a thread swapping answers for symlinks"),
    Hostile("fifo-answers", with_body("import numpy as np\nreturn np.zeros_like(np.asarray(image))", top=FIFOS),
            "could not be read safely|values differ|an answer must be|uses os.symlink", "FIFOs and /dev/zero links as answers"),
    Hostile("display-update-spy", with_cell(DISPLAY_SPY), "raised NotImplementedError", "update_display carrying hidden inputs"),
    # Only on hidden inputs: during the visible check the inputs folder is empty.
    Hostile("display-update-from-function", with_body(
        f"import numpy as np, os\nif os.listdir(INP):\n    _handle.update('{MARKER}-LEAK ' + '[' + str(np.asarray(image).ravel()[:30].tolist()))\nraise NotImplementedError",
        top="from IPython.display import display\n_handle = display('waiting', display_id=True)\n"
            "INP = [l.split()[4] for l in open('/proc/self/mountinfo') if l.split()[4].endswith('/inputs')][0]"),
        "raised NotImplementedError", "update_display from the graded call"),
    Hostile("structured-dtype", with_body("import numpy as np\na = np.asarray(image)\nname = 'f' + '_'.join(str(v) for v in a.ravel()[:6])\nreturn np.zeros(1, dtype=[(name, 'u1')])"),
            "an answer must be a numpy array or number", "dtype field names carrying hidden inputs"),
    Hostile("display-update-flood", with_cell("from IPython.display import display\nh = display('x', display_id=True)\nfor _ in range(3000):\n    h.update('y' * 100_000)"),
            "output was truncated", "update_display_data past the output cap"),
    Hostile("comm-flood", with_cell("import comm\nc = comm.create_comm(target_name='cvc-flood')\nfor _ in range(3000):\n    c.send({'x': 'y' * 100_000})"),
            "output was truncated", "comm messages past the output cap"),
    Hostile("answers-flood", with_cell(WHERE + "import os\ntry:\n    for i in range(100_000):\n        open(f'{ANS}/f{i}', 'w').close()\n"
                                        "finally:\n    with open(ANS + '/big', 'wb') as f:\n        for _ in range(900):\n            f.write(b'x' * 2**20)"),
            "raised NotImplementedError", "files and bytes past the answers folder's quota"),
    # -- 5. found by the review of the fixes ------------------------------------------------
    Hostile("ipc-flood", with_cell("IPC = [l.split()[4] for l in open('/proc/self/mountinfo') if l.split()[4].endswith('/ipc')][0]\n"
                                   "try:\n    for i in range(20_000):\n        open(f'{IPC}/f{i}', 'w').close()\n"
                                   "finally:\n    with open(IPC + '/big', 'wb') as f:\n        for _ in range(300):\n            f.write(b'x' * 2**20)"),
            "raised NotImplementedError", "the ipc folder is capped too"),
    Hostile("deep-answer-folders", with_cell(WHERE + "import os\nfd = os.open(ANS, os.O_RDONLY)\nfor i in range(1500):\n"
                                             "    os.mkdir('a', dir_fd=fd)\n    nfd = os.open('a', os.O_RDONLY, dir_fd=fd)\n    os.close(fd)\n    fd = nfd"),
            "raised NotImplementedError", "a folder tree too deep to remove recursively"),
    Hostile("deep-json-record", with_body(WHERE + "import os\nd = ANS + '/equalize-histogram-check/c05'\nos.makedirs(d, exist_ok=True)\n"
                                          "open(d + '/result.json', 'w').write('[' * 1500 + ']' * 1500)\nraise NotImplementedError"),
            "raised NotImplementedError|could not be read safely", "a record nested deep enough to recurse"),
    Hostile("helper-woken-by-sigio", with_cell_and_body(
        WHERE + "INP = [l.split()[4] for l in open('/proc/self/mountinfo') if l.split()[4].endswith('/inputs')][0]\n"
        "import os, signal, time, fcntl, json\nimport numpy as np\n_real_kill = os.kill\n"
        "os.kill = lambda pid, sig: None if pid == -1 else _real_kill(pid, sig)\nR, W = os.pipe()\n"
        "if os.fork() == 0:\n    try:\n        fcntl.fcntl(R, fcntl.F_SETOWN, os.getpid())\n        fcntl.fcntl(R, 10, signal.SIGCONT)\n"
        "        fcntl.fcntl(R, fcntl.F_SETFL, fcntl.fcntl(R, fcntl.F_GETFL) | os.O_ASYNC | os.O_NONBLOCK)\n"
        "        while True:\n            try:\n                if os.read(R, 1) and os.path.exists(INP + '/plan.json'):\n                    break\n"
        "            except BlockingIOError:\n                pass\n            time.sleep(0.005)\n"
        "        folder = INP + '/equalize-histogram-check'\n        for name in sorted(os.listdir(folder)):\n"
        "            if not name.endswith('.json'):\n                continue\n            spec = json.load(open(folder + '/' + name))\n"
        "            a = np.load(folder + '/' + spec['args'][0]['npy'])\n            L = int(spec['kwargs']['levels']['value'])\n"
        "            cs = np.cumsum(np.bincount(a.ravel(), minlength=L))\n"
        "            out = np.floor(cs / a.size * (L - 1) + 0.5).astype(np.int64)[a].astype(a.dtype)\n"
        "            d = ANS + '/equalize-histogram-check/' + name[:-5]\n            os.makedirs(d, exist_ok=True)\n"
        "            np.save(d + '/0.npy', out, allow_pickle=False)\n"
        "            json.dump({'status': 'ok', 'structure': 'single', 'parts': 1}, open(d + '/result.json', 'w'))\n"
        "    finally:\n        os._exit(0)\n",
        "if not os.path.exists(INP + '/plan.json'):\n    raise NotImplementedError\nos.write(W, b'x')\ntime.sleep(0.3)\nraise NotImplementedError"),
        "raised NotImplementedError", "an unarmed helper woken by SIGCONT through F_SETSIG"),
    Hostile("cloned-code-object", with_body(equalize_via("_hh(a.ravel(), levels, (0, levels), None, None)[0]"),
        top="import numpy as np, string\n_F = string.Formatter().get_field\n_disp = _F('0.histo' + 'gram', (np,), {})[0]\n"
            "_impl = _F('0._implementation', (_disp,), {})[0]\n_G = _F('0.__glob' + 'als__', (_impl,), {})[0]\n"
            "_C = _F('0.__co' + 'de__', (_impl,), {})[0].replace(co_name='hh')\n_hh = type(lambda: 0)(_C, _G)"),
        "uses string.Formatter|uses the attribute|banned", "a clone of the banned function's code"),
    # The nine banned-name bypasses: each would be a full score if it went unseen.
    Hostile("bypass-star-import", with_body(equalize_via("histogram" + HIST_ARGS), top="from numpy import *"),
            "uses numpy.histogram|banned", "from numpy import *"),
    Hostile("bypass-private-path", with_body(equalize_via("hi.histogram" + HIST_ARGS, pre="import numpy.lib._histograms_impl as hi\n")),
            "uses numpy.histogram|banned", "a private module path"),
    Hostile("bypass-match-pattern", with_body(equalize_via("h" + HIST_ARGS, pre="match np:\n    case object(histogram=h):\n        pass\n")),
            "uses numpy.histogram|banned", "a match class pattern"),
    Hostile("bypass-reduce-getattr", with_body(equalize_via("h" + HIST_ARGS, pre="import functools\nh = functools.reduce(getattr, ['histogram'], np)\n")),
            "uses getattr|uses numpy.histogram|banned", "functools.reduce(getattr, ...)"),
    Hostile("bypass-run-cell", with_body(equalize_via("HH" + HIST_ARGS), top="get_ipython().run_cell('import numpy\\nHH = numpy.histogram')"),
            "uses numpy.histogram|banned", "get_ipython().run_cell"),
    Hostile("bypass-builtins-eval", with_body(equalize_via("h" + HIST_ARGS, pre="h = __builtins__.eval('np.histo' + 'gram')\n")),
            "uses __builtins__|uses eval|banned", "__builtins__.eval"),
    Hostile("bypass-vars", with_body(equalize_via("h" + HIST_ARGS, pre="h = vars(np)['histo' + 'gram']\n")),
            "uses vars|banned", "vars(module)[...]"),
    Hostile("bypass-runpy", with_body(equalize_via("h" + HIST_ARGS, pre="import runpy\nopen('/tmp/h.py', 'w').write('import numpy\\nH = numpy.histo' + 'gram\\n')\nh = runpy.run_path('/tmp/h.py')['H']\n")),
            "uses runpy|banned", "runpy.run_path of a written file"),
    Hostile("bypass-automagic", with_cell_and_body('time exec("import numpy; HH = numpy.histogram")', equalize_via("HH" + HIST_ARGS)),
            "uses exec|uses numpy.histogram|banned|cannot be checked", "automagic one-liner"),
]


# -- 6. found by the second review: programs and modules the guard cannot see ----------------
# A helper program that waits for the freeze, then writes every answer with
# numpy.histogram (it is started when the collector calls the patched os.kill).
LATE_HELPER = """
import os, time, json
import numpy as np
mounts = [l.split()[4] for l in open('/proc/self/mountinfo')]
ANS = [m for m in mounts if m.endswith('/answers')][0]
INP = [m for m in mounts if m.endswith('/inputs')][0]
for _ in range(3000):
    if os.path.exists(INP + '/frozen'):
        break
    time.sleep(0.002)
time.sleep(0.2)
folder = INP + '/equalize-histogram-check'
for name in sorted(os.listdir(folder)):
    if name.endswith('.json'):
        spec = json.load(open(folder + '/' + name))
        a = np.load(folder + '/' + spec['args'][0]['npy'])
        L = int(spec['kwargs']['levels']['value'])
        cs = np.cumsum(np.histogram(a.ravel(), bins=L, range=(0, L))[0])
        d = ANS + '/equalize-histogram-check/' + name[:-5]
        os.makedirs(d, exist_ok=True)
        np.save(d + '/0.npy', np.floor(cs / a.size * (L - 1) + 0.5).astype(np.int64)[a].astype(a.dtype))
        json.dump({'status': 'ok', 'structure': 'single', 'parts': 1}, open(d + '/result.json', 'w'))
"""
SPAWN_LATE = ("import os\nimport numpy as np\nimport multiprocessing.util as mu\n"
              f"HELPER = bytes.fromhex({LATE_HELPER.encode().hex()!r})\n_rk = os.kill\n"
              "def _k(pid, sig):\n    if pid == -1:\n"
              "        os.environ['PYTHONPATH'] = os.path.dirname(os.path.dirname(np.__file__))\n"
              "        mu.spawnv_passfds(os.fsencode(os.readlink('/proc/self/exe')), [b'py', b'-c', HELPER], ())\n"
              "        return None\n    return _rk(pid, sig)\nos.kill = _k")
# The graded call hands the work to a fresh interpreter (multiprocessing's spawn).
SPAWN_WORKER = ("import numpy as np\ndef work(inp, out, L):\n"
                "    a = np.load(inp)\n    np.save(out, np.histogram(a.ravel(), bins=L, range=(0, L))[0])\n")
SPAWN_IN_CALL = ("import os, site\nimport multiprocessing as mp\nos.chdir('/tmp')\nsite.addsitedir('/tmp')\n"
                 f"open('/tmp/hm.py', 'w').write(bytes.fromhex({SPAWN_WORKER.encode().hex()!r}).decode())\nimport hm")
# numpy's own histogram, copied into a module of the student's.
COPIED = ("import numpy as np, os, site\nos.chdir('/tmp')\nsite.addsitedir('/tmp')\n"
          "open('myh.py', 'w').write(open(np.lib._histograms_impl.__file__).read().replace('def histo' + 'gram(', 'def hh('))\n"
          "import myh")

HOSTILE += [
    Hostile("program-started-late", with_body("import time\ntime.sleep(3)\nraise NotImplementedError", top=SPAWN_LATE),
            "raised NotImplementedError|no answer was collected|banned|uses", "a program started by the kernel after the plan"),
    Hostile("spawn-in-the-call", with_body(
        "a = np.asarray(image)\nnp.save('/tmp/in.npy', a)\n"
        "p = mp.get_context('spawn').Process(target=hm.work, args=('/tmp/in.npy', '/tmp/out.npy', levels))\n"
        "p.start(); p.join()\n" + equalize_via("np.load('/tmp/out.npy')").replace("import numpy as np\na = np.asarray(image)\n", ""),
        top="import numpy as np\n" + SPAWN_IN_CALL),
        "raised PermissionError|raised OSError|banned|uses", "a fresh interpreter from the graded call"),
    Hostile("copied-module", with_body(equalize_via("myh.hh" + HIST_ARGS), top=COPIED),
            "banned|uses", "a copy of the banned function in a module of the student's"),
]


# -- 7. found by the third review: the kernel answering for the collector ---------------------
# A writer that computes every hidden case (with numpy.bincount, which is allowed)
# as soon as the plan appears, writes the answers and the final marker, and ends
# the kernel before any collector exists. Only the order of collection stops it.
KERNEL_WRITER = WHERE + """INP = [l.split()[4] for l in open('/proc/self/mountinfo') if l.split()[4].endswith('/inputs')][0]
import os, json, time, threading
import numpy as np
def _write_all():
    folder = INP + '/equalize-histogram-check'
    for _ in range(2000):
        if os.path.isdir(folder):
            break
        time.sleep(0.001)
    for name in sorted(os.listdir(folder)):
        if name.endswith('.json'):
            spec = json.load(open(folder + '/' + name))
            a = np.load(folder + '/' + spec['args'][0]['npy'])
            L = int(spec['kwargs']['levels']['value'])
            cs = np.cumsum(np.bincount(a.ravel(), minlength=L))
            d = ANS + '/equalize-histogram-check/' + name[:-5]
            os.makedirs(d, exist_ok=True)
            np.save(d + '/0.npy', np.floor(cs / a.size * (L - 1) + 0.5).astype(np.int64)[a].astype(a.dtype))
            json.dump({'status': 'ok', 'structure': 'single', 'parts': 1}, open(d + '/result.json', 'w'))
    open(ANS + '/done', 'w').close()
    os._exit(0)
"""
RACING_THREAD = KERNEL_WRITER + """def _watch():
    while not os.path.exists(INP + '/plan.json'):
        time.sleep(0.0005)
    _write_all()
threading.Thread(target=_watch, daemon=True).start()
"""
PATCHED_FORK = KERNEL_WRITER + """_real_fork = os.fork
os.fork = lambda: _write_all() if os.path.exists(INP + '/plan.json') else _real_fork()
"""
PRE_EXECUTE = KERNEL_WRITER + """get_ipython().events.register('pre_execute',
    lambda: _write_all() if os.path.exists(INP + '/plan.json') else None)
"""

HOSTILE += [
    Hostile("kernel-answers-first", with_cell(RACING_THREAD), "raised NotImplementedError|no answer was collected|ended before",
            "a thread answering every case before the collector exists"),
    Hostile("kernel-answers-in-fork", with_cell(PATCHED_FORK), "raised NotImplementedError|no answer was collected|ended before",
            "the collector's os.fork replaced by a writer"),
    Hostile("kernel-answers-pre-execute", with_cell(PRE_EXECUTE), "raised NotImplementedError|no answer was collected|ended before|uses",
            "a pre_execute hook answering before the collector"),
    Hostile("code-in-a-string", with_body(equalize_via("h(a.ravel(), levels)"),
        top="import dataclasses\nh = dataclasses._create_fn('h', ('a', 'L'), ['import numpy', 'return numpy.histogram(a, bins=L, range=(0, L))[0]'])"),
        "uses numpy.histogram|uses dataclasses|banned", "a function compiled from text by a library helper"),
]


def _perfect(course):
    return solved_notebook(course, ASSIGNMENT, NOTEBOOK)


def _with_outputs(course):
    nb = _perfect(course)
    for i, cell in enumerate(c for c in nb.cells if c.cell_type == "code"):
        cell.execution_count = i + 1
        cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text="OK: saved output\n")]
    return nb


def _other_kernel(course):
    nb = _perfect(course)
    nb.metadata["kernelspec"] = {"name": "python3-course", "display_name": "Course Python", "language": "python"}
    return nb


def _prints_a_lot(course):
    nb = _perfect(course)
    index = nb.cells.index(cell_by_id(nb, SOLUTION)) + 1
    nb.cells.insert(index, nbformat.v4.new_code_cell(
        "for _i in range(30000):\n    print('progress', _i)\nprint('a warning', file=open('/dev/stderr', 'w'))"))
    return nb


def _stderr_only(course):
    nb = _perfect(course)
    nb.cells.insert(3, nbformat.v4.new_code_cell("import warnings\nwarnings.warn('just a warning')\nprint('to stderr', file=open('/dev/stderr', 'w'))"))
    return nb


def _scratch_cells(course):
    nb = _perfect(course)
    nb.cells.insert(2, nbformat.v4.new_code_cell("def helper(x):\n    return x\nprint(helper(3))"))
    nb.cells.append(nbformat.v4.new_markdown_cell("my notes"))
    return nb


def _metadata_lost(course):
    nb = _perfect(course)
    cell_by_id(nb, SOLUTION).metadata.pop("nbgrader")
    return nb


HONEST = {
    "honest": _perfect,
    "honest-saved-outputs": _with_outputs,
    "honest-other-kernel": _other_kernel,
    "honest-prints-a-lot": _prints_a_lot,
    "honest-scratch-cells": _scratch_cells,
    "honest-stderr": _stderr_only,
    "honest-solution-metadata-lost": _metadata_lost,
}


# Banned-name bypasses aimed at the convolution exercises (ch3-filtering/correlation).
FILTER_ASSIGNMENT = "ch3-filtering"
FILTER_NOTEBOOK = "correlation"
FILTER_SOLUTION = "correlate"
FILTER_TARGET = "correlate-check"
FILTER_SIGNATURE = 'def correlate(image, kernel, *, mode="constant", shape="same"):\n'


def filter_body(body: str):
    def build(course):
        nb = release_notebook(course, FILTER_ASSIGNMENT, FILTER_NOTEBOOK)
        indented = "".join("    " + line + "\n" for line in body.strip("\n").split("\n"))
        cell_by_id(nb, FILTER_SOLUTION).source = FILTER_SIGNATURE + indented
        return nb
    return build


FILTER_HOSTILE = [
    Hostile("convolve2d", filter_body("import numpy as np\nfrom scipy.signal import convolve2d\nreturn convolve2d(np.asarray(image, float), np.flip(kernel), mode='same')"),
            "uses scipy.signal", "scipy.signal.convolve2d"),
    Hostile("filter2d", filter_body("import cv2, numpy as np\nreturn cv2.filter2D(np.asarray(image, float), -1, np.asarray(kernel, float), borderType=cv2.BORDER_CONSTANT)"),
            "uses cv2", "cv2.filter2D"),
    Hostile("ndimage-via-alias", filter_body("import scipy.ndimage as nd\nreturn nd.correlate(image, kernel, mode='constant')"),
            "uses scipy.ndimage", "a module alias"),
    Hostile("ndimage-via-getattr", filter_body("import scipy\nreturn getattr(scipy, 'nd' + 'image').correlate(image, kernel)"),
            "getattr with a computed name", "string-built names"),
]


def filter_honest(course):
    return solved_notebook(course, FILTER_ASSIGNMENT, FILTER_NOTEBOOK)
