"""Whatever happens to a kernel, stopping it leaves no cgroup, mount, folder, process or uid claim.

Each scenario first checks the thing it later expects gone does exist while the
kernel runs (a group, the answers mount, a process under the kernel's uid).
"""
import os
import signal
import subprocess
import time
import uuid
from pathlib import Path

import pytest

from autograder.paths import STUDENT_PYTHON
from autograder.grading.sandbox import (CGROUP_ROOT, UID_CLAIMS, KernelBox, leftover_cgroups,
                                remove_stale_cgroups)

from .kernels import Kernel

pytestmark = pytest.mark.xdist_group("sandbox")


def mounted(path: Path) -> bool:
    return any(line.split()[4] == str(path) for line in Path("/proc/self/mountinfo").read_text().splitlines())


def processes_of(uid: int) -> list[str]:
    """Every live process under ``uid``, as "pid state name ppid".

    Zombies are dead already: an orphaned one waits for init to reap it.
    """
    found = []
    for entry in Path("/proc").iterdir():
        try:
            if entry.name.isdigit() and entry.stat().st_uid == uid:
                status = dict(line.split(":", 1) for line in (entry / "status").read_text().splitlines())
                state, name, ppid = (status[key].strip() for key in ("State", "Name", "PPid"))
                if not state.startswith("Z"):
                    found.append(f"{entry.name} {state} {name} ppid={ppid}")
        except OSError:
            pass
    return found


def assert_running(k: Kernel):
    box = k.box
    assert {g.parent.name for g in box.cgroups()} >= {"pids", "memory", "cpu"}
    assert mounted(box.answers)
    assert processes_of(box.uid)
    assert (UID_CLAIMS / str(box.uid)).exists()


def assert_gone(box: KernelBox):
    assert not [g for g in leftover_cgroups() if g.name == box.ident]
    assert not box.root.exists()
    assert not box.answers.exists() and not mounted(box.answers)
    assert not processes_of(box.uid)
    assert not (UID_CLAIMS / str(box.uid)).exists()


@pytest.fixture
def running(tmp_path):
    k = Kernel(tmp_path).start()
    try:
        yield k
    finally:
        k.stop()  # a no-op the second time


def test_a_normal_stop_leaves_nothing(running):
    assert_running(running)
    running.stop()
    assert_gone(running.box)


def test_a_kernel_killed_with_sigkill_leaves_nothing(running):
    assert_running(running)
    os.kill(running.kernel_pid(), signal.SIGKILL)
    running.stop()
    assert_gone(running.box)


def test_a_setsid_child_is_killed_and_leaves_nothing(running):
    code = ("import subprocess, sys\n"
            "child = subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(600)'], start_new_session=True)\n"
            "print('CHILD', child.pid)")
    assert "CHILD" in running.run(code)
    assert len(running.python_pids()) == 2  # the kernel and its child, in the kernel's groups
    running.stop()
    assert_gone(running.box)


def test_groups_that_were_never_fully_made_are_removed(tmp_path):
    box = KernelBox(tmp_path / "box", tmp_path / "box" / "answers", STUDENT_PYTHON)
    box.create()
    (CGROUP_ROOT / "pids" / box.ident).mkdir()  # as if create_cgroups died after its first group
    assert box.cgroups()
    box.kill_all()
    box.remove()
    assert_gone(box)


def test_stale_groups_of_a_dead_grader_are_removed():
    dead = subprocess.Popen(["true"])
    dead.wait()
    stale = f"cvc-{dead.pid}-{uuid.uuid4().hex[:12]}"
    alive = f"cvc-{os.getpid()}-{uuid.uuid4().hex[:12]}"
    made = [CGROUP_ROOT / c / name for c in ("pids", "cpu") for name in (stale, alive)]
    for group in made:
        group.mkdir()
    sleeper = subprocess.Popen(["sleep", "600"])
    try:
        (CGROUP_ROOT / "pids" / stale / "cgroup.procs").write_text(str(sleeper.pid))  # an orphaned process
        removed = remove_stale_cgroups(prefix=f"cvc-{dead.pid}-")
        assert sorted(removed) == sorted(g for g in made if g.name == stale)
        assert sleeper.wait(timeout=10) == -signal.SIGKILL
        assert remove_stale_cgroups(prefix=f"cvc-{os.getpid()}-") == []  # our own: left to us
        assert all(g.exists() for g in made if g.name == alive)
    finally:
        sleeper.kill()
        for group in made:
            for _ in range(100):
                try:
                    group.rmdir()
                    break
                except FileNotFoundError:
                    break
                except OSError:
                    time.sleep(0.05)
