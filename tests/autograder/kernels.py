"""Start a real student kernel (sandboxed or not) and run code in it, for the probes."""
from __future__ import annotations

import asyncio
import contextlib
import uuid
from pathlib import Path

from autograder.grading.kernel import StudentKernelManager
from autograder.paths import STUDENT_PYTHON
from autograder.grading.sandbox import KernelBox, Limits


class Kernel:
    def __init__(self, root: Path, *, sandboxed=True, limits=Limits(), cap_drop=True, seccomp=True):
        self.box = KernelBox(root / uuid.uuid4().hex[:10], root / f"answers-{uuid.uuid4().hex[:6]}",
                             STUDENT_PYTHON, limits, cap_drop=cap_drop, seccomp=seccomp)
        self.sandboxed = sandboxed
        self.loop = asyncio.new_event_loop()

    def _run(self, coro):
        return self.loop.run_until_complete(coro)

    def start(self):
        self.box.create()
        if self.sandboxed:
            self.box.create_cgroups()
        self.km = StudentKernelManager(box=self.box, sandboxed=self.sandboxed)
        self._run(self.km.start_kernel())
        self.kc = self.km.client()
        self.kc.start_channels()
        self._run(self.kc.wait_for_ready(timeout=60))
        return self

    def run(self, code: str, timeout: float = 60) -> str:
        """Execute ``code``; return its stdout plus the error name, if any."""
        chunks = []

        def hook(msg):
            content = msg["content"]
            if msg["msg_type"] == "stream":
                chunks.append(content["text"])
            elif msg["msg_type"] == "error":
                chunks.append(f"ERROR {content['ename']}: {content['evalue']}")

        self._run(self.kc.execute_interactive(code, output_hook=hook, timeout=timeout))
        return "".join(chunks)

    def host_pids(self) -> list[int]:
        """Host pids of every process in the kernel's pids cgroup (bwrap included)."""
        try:
            return [int(p) for p in (self.box._cgroup("pids") / "cgroup.procs").read_text().split()]
        except OSError:
            return []

    def python_pids(self) -> list[int]:
        """Host pids of the kernel's Python processes (not bwrap's)."""
        pids = []
        for pid in self.host_pids():
            try:
                if Path(f"/proc/{pid}/comm").read_text().startswith("python"):
                    pids.append(pid)
            except OSError:
                pass
        return pids

    def kernel_pid(self) -> int:
        """Host pid of the ipykernel process itself."""
        if not self.sandboxed:
            return self.km.provisioner.process.pid
        for pid in self.python_pids():
            if b"ipykernel_launcher" in Path(f"/proc/{pid}/cmdline").read_bytes():
                return pid
        raise LookupError("the kernel's Python process is not in its cgroup")

    def stop(self):
        if self.loop.is_closed():
            return  # stopped already
        with contextlib.suppress(Exception):
            self.kc.stop_channels()
        with contextlib.suppress(Exception):
            self._run(self.km.shutdown_kernel(now=True))
        self.box.kill_all()
        self.box.remove()
        self.loop.close()


@contextlib.contextmanager
def kernel(root: Path, **kwargs):
    k = Kernel(root, **kwargs).start()
    try:
        yield k
    finally:
        k.stop()
