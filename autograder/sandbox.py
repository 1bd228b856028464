"""The sandbox around a student kernel: bubblewrap, cgroups and rlimits.

Measured on the course machines (as root): bwrap keeps every capability
unless told ``--cap-drop ALL``; ``RLIMIT_NPROC`` does not bind root, so the
process and memory caps are cgroup-v1 ``pids`` and ``memory`` limits; CPU
seconds and file size are rlimits. Binds are an allow-list: the system's
``/usr``, the Python the student venv was made from, the student venv, and
this kernel's own folders. Everything else (the repository, ``solutions/``,
the course's ``source/``, ``hidden/``, the gradebook, other students, ``/root``)
simply does not exist inside.
"""
from __future__ import annotations

import os
import shlex
import shutil
import signal
import sys
import uuid
from dataclasses import dataclass, field
from pathlib import Path

CGROUP_ROOT = Path("/sys/fs/cgroup")
# /etc files Python, numpy and matplotlib look at; each is bound only if present.
ETC_FILES = ["ld.so.cache", "nsswitch.conf", "passwd", "group", "localtime", "hosts", "mime.types"]


class SandboxUnavailable(RuntimeError):
    """bubblewrap (or a cgroup controller) is missing: grading refuses to run unsandboxed."""


@dataclass(frozen=True)
class Limits:
    """Resource limits of one student kernel."""

    memory_bytes: int = 2 * 1024**3
    pids: int = 64
    cpu_seconds: int = 600
    file_bytes: int = 64 * 1024**2
    tmp_bytes: int = 128 * 1024**2


def bwrap_path() -> str:
    # CVC_BWRAP names another bwrap binary (the tests use it to simulate a missing one).
    wanted = os.environ.get("CVC_BWRAP")
    if wanted is not None:
        path = wanted if Path(wanted).is_file() else None
    else:
        path = shutil.which("bwrap") or ("/usr/bin/bwrap" if Path("/usr/bin/bwrap").exists() else None)
    if not path:
        raise SandboxUnavailable(
            "bubblewrap is not installed, so student code cannot be sandboxed.\n"
            "Install it with:  apt-get install -y bubblewrap   (or run `make env`)\n"
            "Only `--no-sandbox` grades without it, with the grader's own rights.")
    return path


@dataclass
class KernelBox:
    """One kernel's private folders on the host, bound at the same paths inside.

    ``ipc`` holds the connection file and sockets (0700), ``work`` is the
    read-only working copy, ``inputs`` stays empty until the collection step,
    and ``answers`` is the one writable bind besides ``ipc``.
    """

    root: Path
    answers: Path
    python: Path
    limits: Limits = field(default_factory=Limits)
    # Only the sandbox tests turn this off, to show the remount probe succeeds without it.
    cap_drop: bool = True
    ident: str = field(default_factory=lambda: f"cvc-{uuid.uuid4().hex[:12]}")

    @property
    def ipc(self) -> Path:
        return self.root / "ipc"

    @property
    def work(self) -> Path:
        return self.root / "work"

    @property
    def inputs(self) -> Path:
        return self.root / "inputs"

    def create(self, work_from: Path | None = None) -> None:
        self.root.mkdir(parents=True, exist_ok=True)
        for folder in (self.ipc, self.inputs, self.answers):
            folder.mkdir(parents=True, exist_ok=True)
            os.chmod(folder, 0o700)
        if work_from is not None:
            shutil.copytree(work_from, self.work, dirs_exist_ok=True,
                            ignore=shutil.ignore_patterns("*.ipynb"))
        self.work.mkdir(exist_ok=True)

    def grant_kernel_files(self, connection_file: Path) -> None:
        """Make the files the kernel must read or write its own (placeholder: root kernel)."""

    def remove(self) -> None:
        shutil.rmtree(self.root, ignore_errors=True)

    # -- cgroups -----------------------------------------------------------
    def _cgroup(self, controller: str) -> Path:
        return CGROUP_ROOT / controller / self.ident

    def create_cgroups(self) -> None:
        for controller in ("pids", "memory"):
            if not (CGROUP_ROOT / controller).is_dir():
                raise SandboxUnavailable(f"the cgroup v1 {controller} controller is not mounted")
        pids = self._cgroup("pids")
        pids.mkdir(exist_ok=True)
        (pids / "pids.max").write_text(str(self.limits.pids))
        memory = self._cgroup("memory")
        memory.mkdir(exist_ok=True)
        (memory / "memory.limit_in_bytes").write_text(str(self.limits.memory_bytes))
        swap = memory / "memory.memsw.limit_in_bytes"
        if swap.exists():
            swap.write_text(str(self.limits.memory_bytes))

    def kill_all(self) -> None:
        """Kill every process left in this kernel's cgroups, then remove them."""
        for controller in ("pids", "memory"):
            group = self._cgroup(controller)
            if not group.exists():
                continue
            for _ in range(50):
                try:
                    pids = [int(p) for p in (group / "cgroup.procs").read_text().split()]
                except OSError:
                    break
                if not pids:
                    break
                for pid in pids:
                    try:
                        os.kill(pid, signal.SIGKILL)
                    except ProcessLookupError:
                        pass
            try:
                group.rmdir()
            except OSError:
                pass

    def memory_peak(self) -> int | None:
        path = self._cgroup("memory") / "memory.max_usage_in_bytes"
        try:
            return int(path.read_text())
        except (OSError, ValueError):
            return None

    def oom_killed(self) -> bool:
        """Whether the kernel hit its memory limit (the OOM killer ran, or usage reached it)."""
        group = self._cgroup("memory")
        try:
            control = dict(line.split() for line in (group / "memory.oom_control").read_text().splitlines())
            if int(control.get("oom_kill", 0)) > 0:
                return True
            return int((group / "memory.failcnt").read_text()) > 0
        except (OSError, ValueError):
            return False

    # -- the command ---------------------------------------------------------
    def bwrap_args(self, env: dict[str, str]) -> list[str]:
        base = Path(os.path.realpath(self.python)).parent.parent  # the interpreter's prefix
        venv = self.python.parent.parent
        args = [bwrap_path(), *(["--cap-drop", "ALL"] if self.cap_drop else []), "--unshare-all", "--unshare-pid",
                "--die-with-parent", "--new-session", "--clearenv",
                "--ro-bind", "/usr", "/usr",
                "--symlink", "usr/lib", "/lib", "--symlink", "usr/lib64", "/lib64",
                "--symlink", "usr/bin", "/bin", "--symlink", "usr/sbin", "/sbin",
                "--proc", "/proc", "--dev", "/dev",
                "--size", str(self.limits.tmp_bytes), "--tmpfs", "/tmp"]
        if Path("/etc/fonts").is_dir():
            args += ["--ro-bind", "/etc/fonts", "/etc/fonts"]
        for name in ETC_FILES:
            if Path("/etc", name).exists():
                args += ["--ro-bind", f"/etc/{name}", f"/etc/{name}"]
        for ro in sorted({str(base), str(venv)}):
            args += ["--ro-bind", ro, ro]
        args += ["--ro-bind", str(self.work), str(self.work),
                 "--ro-bind", str(self.inputs), str(self.inputs),
                 "--bind", str(self.ipc), str(self.ipc),
                 "--bind", str(self.answers), str(self.answers),
                 # The sandbox's own root (a tmpfs holding the mount points) is read-only too.
                 "--remount-ro", "/",
                 "--chdir", str(self.work)]
        for key, value in env.items():
            args += ["--setenv", key, value]
        return args

    def command(self, inner: list[str], env: dict[str, str]) -> list[str]:
        """``inner`` wrapped in: join the cgroups, set rlimits, exec bwrap."""
        procs = " ".join(shlex.quote(str(self._cgroup(c) / "cgroup.procs")) for c in ("pids", "memory"))
        blocks = self.limits.file_bytes // 512  # ulimit -f counts 512-byte blocks in sh
        script = (f"for f in {procs}; do echo $$ > \"$f\" || exit 97; done; "
                  f"ulimit -t {self.limits.cpu_seconds} && ulimit -f {blocks} || exit 98; exec \"$@\"")
        return ["/bin/sh", "-c", script, "cvc-sandbox", *self.bwrap_args(env), "--", *inner]


def check_available() -> None:
    """Raise :class:`SandboxUnavailable` with the install command if bwrap is missing."""
    bwrap_path()
    if sys.platform != "linux":
        raise SandboxUnavailable("the sandbox needs Linux namespaces")
