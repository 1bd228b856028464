"""Running a submission: the student's kernel and the final collection step.

``StudentKernelManager`` starts ipykernel from the *student* venv (which has
neither ``solutions`` nor ``autograder``) with a scrubbed environment.
``StudentExecute`` is nbgrader's ``Execute`` with two additions: it records
timeouts and a dead kernel as reasons instead of failing the batch, and after
the last student cell it runs the collection step (``kernel_collect.py``)
whose output is thrown away.
"""
from __future__ import annotations

import json
import shutil
import time
from pathlib import Path

from jupyter_client.manager import AsyncKernelManager
from nbclient import NotebookClient
from nbclient.exceptions import DeadKernelError
from nbformat.v4 import new_code_cell
from nbgrader.preprocessors import Execute
from traitlets import Float, Unicode

from . import ledger
from .paths import STUDENT_PYTHON, Course

COLLECTOR = Path(__file__).with_name("kernel_collect.py").read_text()

# Only what Python and BLAS need; nothing that points back at the grader.
KERNEL_ENV = {
    "PATH": "/usr/bin:/bin",
    "HOME": "/tmp",
    "LANG": "C.UTF-8",
    "PYTHONHASHSEED": "0",
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "MPLBACKEND": "Agg",
}


class StudentKernelManager(AsyncKernelManager):
    """Start ipykernel with the student venv's Python and a clean environment."""

    python = Unicode(str(STUDENT_PYTHON)).tag(config=True)

    def format_kernel_cmd(self, extra_arguments=None):
        return [self.python, "-m", "ipykernel_launcher", "-f", self.connection_file,
                *(extra_arguments or [])]

    async def _async_pre_start_kernel(self, **kw):
        cmd, kw = await super()._async_pre_start_kernel(**kw)
        kw["env"] = dict(KERNEL_ENV)
        return cmd, kw


def collection_plan(manifest: dict) -> list[dict]:
    """What the collection step asks for: functions with case ids, or variable names."""
    plan = []
    for test_id, entry in manifest["tests"].items():
        item = {"test": test_id, "kind": entry["kind"], "cases": [c["id"] for c in entry["cases"]]}
        if entry["kind"] == "call":
            item["function"] = entry["function"]
        plan.append(item)
    return plan


class StudentExecute(Execute):
    """nbgrader's Execute, in the student venv, followed by the collection step."""

    course_root = Unicode("").tag(config=True)
    case_seconds = Float(10.0, help="Soft time limit of one hidden case.").tag(config=True)

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("kernel_manager_class", StudentKernelManager)
        super().__init__(*args, **kwargs)

    def preprocess(self, nb, resources=None, km=None):
        NotebookClient.__init__(self, nb, km)
        self.reset_execution_trackers()
        self._check_assign_resources(resources)
        info = resources["nbgrader"]
        course = Course.at(self.course_root)
        where = (course, info["assignment"], info["student"], info["notebook"])
        hidden = course.hidden(info["assignment"], info["notebook"])
        answers = course.answers(info["student"], info["assignment"], info["notebook"])
        shutil.rmtree(answers, ignore_errors=True)
        answers.mkdir(parents=True)
        with self.setup_kernel():
            reply = self.wait_for_reply(self.kc.kernel_info())
            self.nb.metadata["language_info"] = reply["content"]["language_info"]
            for index, cell in enumerate(self.nb.cells):
                started = time.monotonic()
                try:
                    self.preprocess_cell(cell, resources, index)
                except DeadKernelError:
                    ledger.add_reason(*where, f"the kernel died in cell {index + 1}; later cells did not run")
                    return self.nb, self.resources
                if cell.cell_type == "code" and time.monotonic() - started >= self.timeout:
                    ledger.add_reason(*where, f"cell {index + 1} timed out after {self.timeout} s")
            self._collect(hidden, answers, where)
        return self.nb, self.resources

    def _collect(self, hidden: Path, answers: Path, where) -> None:
        manifest_path = hidden / "manifest.json"
        if not manifest_path.exists():
            return
        plan = collection_plan(json.loads(manifest_path.read_text()))
        source = (f"{COLLECTOR}\n_cvc_collect({plan!r}, {str(hidden / 'inputs')!r}, "
                  f"{str(answers)!r}, {self.case_seconds!r})\ndel _cvc_collect\n")
        cell = new_code_cell(source)
        cases = sum(len(item["cases"]) for item in plan)
        cell_timeout = self.timeout
        self.timeout = int(cases * self.case_seconds + 30)
        # nbclient writes the cell back into the notebook by index, so it is
        # appended for the call and removed after: whatever it printed is discarded.
        self.nb.cells.append(cell)
        try:
            self.execute_cell(cell, len(self.nb.cells) - 1, store_history=False)
        except DeadKernelError:
            ledger.add_reason(*where, "the kernel died while the hidden cases ran")
        finally:
            self.nb.cells.pop()
            self.timeout = cell_timeout
