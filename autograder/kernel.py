"""Running a submission: the student's kernel and the final collection step.

``StudentKernelManager`` starts ipykernel from the *student* venv (which has
neither ``solutions`` nor ``autograder``) with a scrubbed environment, inside
the sandbox of :mod:`autograder.sandbox` unless told not to. ``StudentExecute``
is nbgrader's ``Execute`` plus: wall-clock limits per cell and per notebook,
an output-size cap, timeouts and dead or unresponsive kernels recorded as
reasons (never a crash of the batch), and, after the last student cell, the
collection step (``kernel_collect.py``) whose output is thrown away.
"""
from __future__ import annotations

import json
import queue
import shutil
import subprocess
import time
import uuid
from pathlib import Path

from jupyter_client.kernelspec import KernelSpec
from jupyter_client.manager import AsyncKernelManager
from jupyter_core.utils import run_sync
from nbclient import NotebookClient
from nbclient.exceptions import CellTimeoutError, DeadKernelError
from nbformat.v4 import new_code_cell, new_output
from nbgrader.preprocessors import Execute
from traitlets import Any, Bool, Float, Integer, Unicode

from . import ledger
from .paths import STUDENT_PYTHON, Course
from .sandbox import KernelBox, Limits

COLLECTOR = Path(__file__).with_name("kernel_collect.py").read_text()

# Only what Python and BLAS need; nothing that points back at the grader.
KERNEL_ENV = {
    "PATH": "/usr/bin:/bin",
    "HOME": "/tmp",
    "LANG": "C.UTF-8",
    "PYTHONHASHSEED": "0",
    "PYTHONDONTWRITEBYTECODE": "1",
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "MPLCONFIGDIR": "/tmp/matplotlib",
}


class KernelUnresponsive(RuntimeError):
    """The kernel still did not answer after a timeout and an interrupt."""


class StudentKernelManager(AsyncKernelManager):
    """ipykernel from the student venv, optionally inside a :class:`KernelBox`."""

    python = Unicode(str(STUDENT_PYTHON)).tag(config=True)
    box = Any(None, allow_none=True)
    sandboxed = Bool(True)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        # Interrupts travel as messages: a signal to bwrap would not reach the kernel.
        self._kernel_spec = KernelSpec(argv=[], display_name="Python 3 (student)", language="python",
                                       interrupt_mode="message")

    def format_kernel_cmd(self, extra_arguments=None):
        return [self.python, "-m", "ipykernel_launcher", "-f", self.connection_file,
                *(extra_arguments or [])]

    async def _async_pre_start_kernel(self, **kw):
        if self.box is not None:
            # One 0700 ipc folder per kernel, bound only into its own sandbox.
            self.transport = "ipc"
            self.ip = str(self.box.ipc / "k")
            self.connection_file = str(self.box.ipc / "kernel.json")
        cmd, kw = await super()._async_pre_start_kernel(**kw)
        kw["env"] = dict(KERNEL_ENV)
        # The kernel's own chatter (connection hints, warnings) is not the grader's output.
        kw["stdout"] = kw["stderr"] = subprocess.DEVNULL
        if self.box is not None:
            kw["cwd"] = str(self.box.work)
            if self.sandboxed:
                # The kernel runs as the box's unprivileged uid: it must be able to read
                # the connection file jupyter_client just wrote (as the grader).
                self.box.grant_kernel_files(Path(self.connection_file))
                cmd = self.box.command(cmd, KERNEL_ENV)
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
    """nbgrader's Execute, in the student venv and the sandbox, then the collection step."""

    course_root = Unicode("").tag(config=True)
    case_seconds = Float(10.0, help="Soft time limit of one hidden case.").tag(config=True)
    notebook_timeout = Integer(900, help="Wall-clock seconds for all cells of a notebook.").tag(config=True)
    max_output_bytes = Integer(2_000_000, help="Cap on everything a notebook's cells print.").tag(config=True)
    sandbox = Bool(True, help="Run the kernel under bubblewrap with cgroup limits.").tag(config=True)
    memory_bytes = Integer(Limits.memory_bytes).tag(config=True)
    max_pids = Integer(Limits.pids).tag(config=True)
    cpu_seconds = Integer(Limits.cpu_seconds).tag(config=True)
    file_bytes = Integer(Limits.file_bytes).tag(config=True)

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("kernel_manager_class", StudentKernelManager)
        # The cgroup is killed afterwards anyway: no graceful shutdown to wait for,
        # and no IPython history database to write.
        kwargs.setdefault("shutdown_kernel", "immediate")
        kwargs.setdefault("extra_arguments", ["--HistoryManager.hist_file=:memory:"])
        super().__init__(*args, **kwargs)
        self.box = None

    def create_kernel_manager(self):
        self.km = self.kernel_manager_class(config=self.config, box=self.box, sandboxed=self.sandbox)
        return self.km

    def output(self, outs, msg, display_id, cell_index):
        # Count what the kernel sends before keeping it, so a print loop cannot fill our memory.
        self._output_bytes += len(json.dumps(msg.get("content", {}), default=str))
        if self._output_bytes > self.max_output_bytes:
            if not self._truncated:
                self._truncated = True
                outs.append(new_output("stream", name="stdout",
                                       text="\n[output truncated by the grader: too much output]\n"))
                ledger.add_reason(*self._where, "output was truncated: the notebook printed too much")
            return None
        return super().output(outs, msg, display_id, cell_index)

    def preprocess(self, nb, resources=None, km=None):
        info = resources["nbgrader"]
        course = Course.at(self.course_root)
        self._where = (course, info["assignment"], info["student"], info["notebook"])
        self._output_bytes, self._truncated = 0, False
        hidden = course.hidden(info["assignment"], info["notebook"])
        answers = course.answers(info["student"], info["assignment"], info["notebook"])
        shutil.rmtree(answers, ignore_errors=True)
        limits = Limits(memory_bytes=self.memory_bytes, pids=self.max_pids,
                        cpu_seconds=self.cpu_seconds, file_bytes=self.file_bytes)
        self.box = KernelBox(course.root / "grading" / "kernels" / uuid.uuid4().hex[:12],
                             answers, Path(self.kernel_manager_class.python.default_value), limits)
        self.box.create(work_from=Path(resources.get("metadata", {}).get("path") or "."))
        resources.setdefault("metadata", {})["path"] = str(self.box.work)
        try:
            if self.sandbox:
                self.box.create_cgroups()
            NotebookClient.__init__(self, nb, km)
            self.reset_execution_trackers()
            self._check_assign_resources(resources)
            self._run(nb, resources, hidden)
        finally:
            if self.box.oom_killed():
                ledger.add_reason(*self._where, "the kernel hit its memory limit")
            self.box.kill_all()
            self.box.remove()
        return self.nb, self.resources

    def _run(self, nb, resources, hidden):
        with self.setup_kernel():
            reply = self.wait_for_reply(self.kc.kernel_info())
            self.nb.metadata["language_info"] = reply["content"]["language_info"]
            started = time.monotonic()
            cell_timeout = self.timeout
            for index, cell in enumerate(self.nb.cells):
                if cell.cell_type != "code":
                    continue
                remaining = self.notebook_timeout - (time.monotonic() - started)
                if remaining <= 1:
                    ledger.add_reason(*self._where, f"the notebook ran out of time ({self.notebook_timeout} s); "
                                                    f"cells from {index + 1} on did not run")
                    break
                self.timeout = int(min(cell_timeout, remaining))
                began = time.monotonic()
                timed_out = False
                try:
                    self.preprocess_cell(cell, resources, index)
                except DeadKernelError:
                    ledger.add_reason(*self._where, f"the kernel died in cell {index + 1}; later cells did not run")
                    return
                except CellTimeoutError:
                    # nbclient gives up waiting for output when the kernel stays busy after the interrupt.
                    timed_out = True
                finally:
                    self.timeout = cell_timeout
                if timed_out or time.monotonic() - began >= min(cell_timeout, remaining) - 0.5:
                    ledger.add_reason(*self._where, f"cell {index + 1} timed out after {cell_timeout} s")
                    try:
                        self._check_responsive()
                    except KernelUnresponsive:
                        ledger.add_reason(*self._where, "the kernel ignored the interrupt and was stopped")
                        return
            self._collect(hidden)

    def _check_responsive(self, seconds: float = 10.0) -> None:
        """Raise KernelUnresponsive unless the kernel answers a kernel_info request in time."""
        msg_id = self.kc.kernel_info()
        deadline = time.monotonic() + seconds
        get = run_sync(self.kc.shell_channel.get_msg)
        while time.monotonic() < deadline:
            try:
                msg = get(timeout=max(0.1, deadline - time.monotonic()))
            except queue.Empty:
                break
            if msg.get("parent_header", {}).get("msg_id") == msg_id:
                return
        raise KernelUnresponsive()

    def _collect(self, hidden: Path) -> None:
        manifest_path = hidden / "manifest.json"
        if not manifest_path.exists():
            return
        plan = collection_plan(json.loads(manifest_path.read_text()))
        # Hidden inputs appear only now, in a folder the sandbox has bound read-only
        # from the start (bwrap cannot add mounts later).
        if (hidden / "inputs").exists():
            shutil.copytree(hidden / "inputs", self.box.inputs, dirs_exist_ok=True)
        self.box.answers.mkdir(parents=True, exist_ok=True)
        source = (f"{COLLECTOR}\n_cvc_collect({plan!r}, {str(self.box.inputs)!r}, "
                  f"{str(self.box.answers)!r}, {self.case_seconds!r})\n")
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
            ledger.add_reason(*self._where, "the kernel died while the hidden cases ran")
        finally:
            self.nb.cells.pop()
            self.timeout = cell_timeout
