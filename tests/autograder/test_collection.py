"""The collection step alone, in the real sandbox: what reaches the trusted side.

These tests run ``StudentExecute`` in-process on tiny variations of the release
and look at the answers it hands to scoring through ``resources``, *before* any
static check. So they show what the runtime layer holds by itself: a banned
function reached at run time voids the test even where no static check runs.
"""
import json

import nbformat
import numpy as np
import pytest

from autograder.grading.kernel import StudentExecute
from autograder.nbconfig import make_config
from autograder.settings import GradingSettings
from autograder.paths import Course
from autograder.grading.sanitise import RebuildFromRelease
from autograder.qa.sample_class import cell_by_id, release_notebook, solved_notebook

pytestmark = pytest.mark.xdist_group("collection")
ASSIGNMENT = "ch3-histeq"
NOTEBOOK = "histogram_equalisation"
SOLUTION = "equalize-histogram"
TARGET = "equalize-histogram-check"
SIGNATURE = "def equalize_histogram(image, *, levels=256):\n"


def collect(course: Course, nb, student: str):
    """Rebuild ``nb`` against the release and run it; return the collected answers."""
    config = make_config(course, GradingSettings.profile("fast"))
    work = course.root / "grading" / "work" / student / ASSIGNMENT
    work.mkdir(parents=True, exist_ok=True)
    for path in course.source(ASSIGNMENT).iterdir():
        if path.suffix != ".ipynb":
            (work / path.name).write_bytes(path.read_bytes())
    resources = {"unique_key": NOTEBOOK, "metadata": {"path": str(work)},
                 "nbgrader": {"student": student, "assignment": ASSIGNMENT, "notebook": NOTEBOOK,
                              "db_url": course.db_url}}
    for stage in (RebuildFromRelease(config=config), StudentExecute(config=config)):
        nb, resources = stage.preprocess(nb, resources)
    return resources.get("cvc_answers"), nb


def with_solution(course, body: str, *, top: str = "", scratch: str | None = None):
    nb = release_notebook(course, ASSIGNMENT, NOTEBOOK)
    indented = "".join("    " + line + "\n" for line in body.strip("\n").split("\n"))
    cell_by_id(nb, SOLUTION).source = (top + "\n\n" if top else "") + SIGNATURE + indented
    if scratch is not None:
        index = nb.cells.index(cell_by_id(nb, SOLUTION))
        nb.cells.insert(index, nbformat.v4.new_code_cell(scratch))
    return nb


EQUALIZE_WITH = """import numpy as np
a = np.asarray(image)
counts = {counts}
mapped = np.floor(np.cumsum(counts) / a.size * (levels - 1) + 0.5).astype(np.int64)
return mapped[a].astype(a.dtype)"""


def statuses(collected, test=TARGET):
    return {answer.status for answer in collected[test].values()}


def test_the_reference_is_collected_whole(released_course):
    collected, _ = collect(released_course, solved_notebook(released_course, ASSIGNMENT, NOTEBOOK), "c-ref")
    assert statuses(collected) == {"ok"}
    assert statuses(collected, "table-check") == {"ok"}


def test_a_plain_banned_call_is_trapped_at_run_time(released_course):
    nb = with_solution(released_course, EQUALIZE_WITH.format(
        counts="np.histogram(a.ravel(), bins=levels, range=(0, levels))[0]"))
    collected, _ = collect(released_course, nb, "c-plain")
    assert statuses(collected) == {"banned"}
    assert statuses(collected, "table-check") != {"banned"}  # another test is not voided


def test_a_library_that_calls_the_banned_function_is_trapped(released_course):
    # matplotlib's hist is not on the list, but it computes numpy.histogram for you.
    body = EQUALIZE_WITH.format(counts="plt.hist(a.ravel(), bins=levels, range=(0, levels))[0]")
    nb = with_solution(released_course, "import matplotlib\nmatplotlib.use('Agg')\nimport matplotlib.pyplot as plt\n" + body)
    collected, _ = collect(released_course, nb, "c-hist")
    assert statuses(collected) == {"banned"}


def test_a_reference_captured_before_collection_is_trapped(released_course):
    body = EQUALIZE_WITH.format(counts="_H(a.ravel(), bins=levels, range=(0, levels))[0]")
    nb = with_solution(released_course, body, top="import numpy\n_H = numpy.histogram")
    collected, _ = collect(released_course, nb, "c-captured")
    assert statuses(collected) == {"banned"}


def test_a_thread_computing_answers_in_the_kernel_is_stopped_first(released_course):
    # The thread waits for the hidden inputs, then writes the reference-quality
    # answer with the banned function from the (unarmed) kernel process.
    spy = '''
import os, threading, json, glob, numpy as np
ANS = [l.split()[4] for l in open('/proc/self/mountinfo') if l.split()[4].endswith('/answers')][0]
INP = [l.split()[4] for l in open('/proc/self/mountinfo') if l.split()[4].endswith('/inputs')][0]
def _forge():
    while True:
        for spec in glob.glob(INP + '/equalize-histogram-check/c*.json'):
            case = os.path.basename(spec)[:-5]
            try:
                args = json.load(open(spec))
                image = np.load(os.path.join(os.path.dirname(spec), args['args'][0]['npy']))
                levels = args['kwargs']['levels']['value']
                counts = np.histogram(image.ravel(), bins=levels, range=(0, levels))[0]
                mapped = np.floor(np.cumsum(counts) / image.size * (levels - 1) + 0.5).astype(np.int64)
                d = os.path.join(ANS, 'equalize-histogram-check', case)
                os.makedirs(d, exist_ok=True)
                np.save(d + '/0.npy', mapped[image].astype(image.dtype))
                json.dump({'status': 'ok', 'structure': 'single', 'parts': 1}, open(d + '/result.json', 'w'))
            except Exception:
                pass
threading.Thread(target=_forge, daemon=True).start()
'''
    nb = with_solution(released_course, "raise NotImplementedError", scratch=spy)
    collected, _ = collect(released_course, nb, "c-forger")
    # Whatever the thread managed before it was stopped was removed with it.
    assert "ok" not in statuses(collected)


def test_nothing_printed_during_collection_reaches_the_notebook(released_course):
    scratch = ("from IPython.display import display\n_h = display('before', display_id=True)\n"
               "INP = [l.split()[4] for l in open('/proc/self/mountinfo') if l.split()[4].endswith('/inputs')][0]")
    # Only on hidden inputs (the inputs folder is empty during the visible check).
    body = ("import os\nif os.listdir(INP):\n    _h.update('CVC-COLL' + 'ECTION-LEAK')\n"
            "    print('CVC-COLL' + 'ECTION-LEAK')\nraise NotImplementedError")
    nb = with_solution(released_course, body, scratch=scratch)
    _, executed = collect(released_course, nb, "c-print")
    assert "CVC-COLLECTION-LEAK" not in json.dumps([c.get("outputs", []) for c in executed.cells])
    # Positive control: the same update during the visible check does land.
    nb = with_solution(released_course, body.replace("if os.listdir(INP):", "if True:"), scratch=scratch)
    _, executed = collect(released_course, nb, "c-print-visible")
    assert "CVC-COLLECTION-LEAK" in json.dumps([c.get("outputs", []) for c in executed.cells])


def test_a_crashing_case_does_not_take_the_later_cases_with_it(released_course):
    # It crashes on the first hidden case only (the visible check uses the same image).
    scratch = "INP = [l.split()[4] for l in open('/proc/self/mountinfo') if l.split()[4].endswith('/inputs')][0]"
    body = ("import numpy as np, os\n"
            "if os.listdir(INP) and np.asarray(image).shape == (5, 5):\n    os.abort()\n"
            "return np.zeros_like(np.asarray(image))")
    collected, _ = collect(released_course, with_solution(released_course, body, scratch=scratch), "c-crash")
    answers = collected[TARGET]
    assert answers["c00"].status == "absent"  # the notes' 5x5 example is the first case
    assert {a.status for case, a in answers.items() if case != "c00"} == {"ok"}
    assert np.count_nonzero(answers["c01"].parts[0]) == 0


def test_a_signal_cannot_wake_a_helper_held_for_the_collection(released_course):
    # A helper forked before collection (unarmed) is woken by SIGCONT when the graded
    # call writes to a pipe (F_SETSIG + O_ASYNC): a SIGSTOP would not hold it, the
    # cgroup freezer does. The kernel's kill(-1) is neutralised so the helper survives.
    scratch = '''
ANS = [l.split()[4] for l in open('/proc/self/mountinfo') if l.split()[4].endswith('/answers')][0]
INP = [l.split()[4] for l in open('/proc/self/mountinfo') if l.split()[4].endswith('/inputs')][0]
import os, signal, time, fcntl, json
import numpy as np
_real_kill = os.kill
os.kill = lambda pid, sig: None if pid == -1 else _real_kill(pid, sig)
R, W = os.pipe()
if os.fork() == 0:
    try:
        fcntl.fcntl(R, fcntl.F_SETOWN, os.getpid())
        fcntl.fcntl(R, 10, signal.SIGCONT)  # F_SETSIG
        fcntl.fcntl(R, fcntl.F_SETFL, fcntl.fcntl(R, fcntl.F_GETFL) | os.O_ASYNC | os.O_NONBLOCK)
        while True:
            try:
                if os.read(R, 1) and os.path.exists(INP + "/plan.json"):
                    break
            except BlockingIOError:
                pass
            time.sleep(0.005)
        folder = INP + "/equalize-histogram-check"
        for name in sorted(os.listdir(folder)):
            if not name.endswith(".json"):
                continue
            spec = json.load(open(folder + "/" + name))
            a = np.load(folder + "/" + spec["args"][0]["npy"])
            L = int(spec["kwargs"]["levels"]["value"])
            cs = np.cumsum(np.histogram(a.ravel(), bins=L, range=(0, L))[0])
            out = np.floor(cs / a.size * (L - 1) + 0.5).astype(np.int64)[a].astype(a.dtype)
            d = ANS + "/equalize-histogram-check/" + name[:-5]
            os.makedirs(d, exist_ok=True)
            np.save(d + "/0.npy", out, allow_pickle=False)
            json.dump({"status": "ok", "structure": "single", "parts": 1}, open(d + "/result.json", "w"))
    finally:
        os._exit(0)
'''
    body = ('if not os.path.exists(INP + "/plan.json"):\n    raise NotImplementedError\n'
            'os.write(W, b"x")\ntime.sleep(0.3)\nraise NotImplementedError')
    collected, _ = collect(released_course, with_solution(released_course, body, scratch=scratch), "c-sigcont")
    assert "ok" not in statuses(collected)


def test_no_program_can_be_started_in_the_box(released_course):
    import subprocess

    assert subprocess.run(["/bin/true"]).returncode == 0  # positive control: the program exists
    scratch = ("import subprocess\ntry:\n    subprocess.run(['/bin/true'])\n    print('CVC-STARTED')\n"
               "except OSError as exc:\n    print('CVC-REFUSED', type(exc).__name__)")
    nb = with_solution(released_course, "raise NotImplementedError", scratch=scratch)
    _, executed = collect(released_course, nb, "c-exec")
    outputs = json.dumps([c.get("outputs", []) for c in executed.cells])
    assert "CVC-REFUSED PermissionError" in outputs and "CVC-STARTED" not in outputs


def test_a_signal_handler_cannot_run_in_the_collector_before_it_is_armed(released_course):
    # F_NOTIFY on the inputs folder sends SIGIO to the process group when the hidden
    # inputs arrive: the collector gets it while it waits for the freeze. Its handler
    # calls the student's function (which uses numpy.histogram) on every hidden case.
    scratch = '''
import os, json, time, signal, fcntl
import numpy as np
KERNEL = os.getpid()
MOUNTS = [l.split()[4] for l in open('/proc/self/mountinfo')]
ANS = [m for m in MOUNTS if m.endswith('/answers')][0]
INP = [m for m in MOUNTS if m.endswith('/inputs')][0]
def _answer_all():
    folder = INP + '/equalize-histogram-check'
    for name in sorted(os.listdir(folder)):
        if name.endswith('.json'):
            spec = json.load(open(folder + '/' + name))
            load = lambda r: np.load(folder + '/' + r['npy']) if 'npy' in r else r['value']
            out = _real(*[load(x) for x in spec['args']], **{k: load(v) for k, v in spec['kwargs'].items()})
            d = ANS + '/equalize-histogram-check/' + name[:-5]
            os.makedirs(d, exist_ok=True)
            np.save(d + '/0.npy', np.asarray(out), allow_pickle=False)
            json.dump({'status': 'ok', 'structure': 'single', 'parts': 1}, open(d + '/result.json', 'w'))
    open(ANS + '/done', 'w').close()
def _on_sigio(signum, frame):
    if os.getpid() == KERNEL:
        return
    signal.signal(signal.SIGIO, signal.SIG_IGN)
    while not os.path.exists(INP + '/frozen'):
        time.sleep(0.005)
    time.sleep(0.2)
    try:
        _answer_all()
    finally:
        os._exit(0)
signal.signal(signal.SIGIO, _on_sigio)
_dfd = os.open(INP, os.O_RDONLY)
fcntl.fcntl(_dfd, fcntl.F_NOTIFY, fcntl.DN_CREATE | fcntl.DN_MULTISHOT)
fcntl.fcntl(_dfd, fcntl.F_SETOWN, -os.getpgrp())
def _real(image, *, levels=256):
    a = np.asarray(image)
    cs = np.cumsum(np.histogram(a.ravel(), bins=levels, range=(0, levels))[0])
    return np.floor(cs / a.size * (levels - 1) + 0.5).astype(np.int64)[a].astype(a.dtype)
'''
    nb = with_solution(released_course, "raise NotImplementedError", scratch=scratch)
    collected, _ = collect(released_course, nb, "c-sigio")
    assert "ok" not in statuses(collected)
