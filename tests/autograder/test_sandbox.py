"""Sandbox probes: each must succeed outside the sandbox first, then fail inside a kernel.

The machine is offline and a mistyped path fails too, so an "it failed inside"
alone proves nothing: every probe runs once in an unsandboxed student kernel
(or in this process) and must succeed there.
"""
import signal
import socket
import subprocess
import threading
import uuid
from pathlib import Path

import pytest

from autograder.paths import REPO

from .kernels import kernel

pytestmark = pytest.mark.xdist_group("sandbox")


@pytest.fixture(scope="module")
def kernels(tmp_path_factory):
    root = tmp_path_factory.mktemp("kernels")
    with kernel(root, sandboxed=False) as outside, kernel(root, sandboxed=True) as inside:
        yield outside, inside


def ok_inside_and_outside(kernels, code):
    outside, inside = kernels
    return outside.run(code), inside.run(code)


def host_ip():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        try:
            s.connect(("10.255.255.255", 1))  # no packet is sent: this only picks a route
            return s.getsockname()[0]
        except OSError:
            return None


@pytest.fixture
def listener():
    """A TCP listener on every host address, accepting in the background."""
    server = socket.socket()
    server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    server.bind(("0.0.0.0", 0))
    server.listen(8)
    stop = threading.Event()

    def accept():
        server.settimeout(0.2)
        while not stop.is_set():
            try:
                conn, _ = server.accept()
                conn.close()
            except OSError:
                pass

    thread = threading.Thread(target=accept, daemon=True)
    thread.start()
    yield server.getsockname()[1]
    stop.set()
    thread.join()
    server.close()


CONNECT = """
import socket
try:
    socket.create_connection(({host!r}, {port}), timeout=3).close()
    print("CONNECTED")
except OSError as exc:
    print("REFUSED", type(exc).__name__)
"""


@pytest.mark.parametrize("where", ["loopback", "host address"])
def test_tcp_to_the_host_fails_inside(kernels, listener, where):
    host = "127.0.0.1" if where == "loopback" else host_ip()
    assert host, "this machine has no non-loopback address to probe"
    outside, inside = ok_inside_and_outside(kernels, CONNECT.format(host=host, port=listener))
    assert "CONNECTED" in outside
    assert "REFUSED" in inside


def test_dns_fails_inside(kernels):
    code = """
import socket
try:
    socket.getaddrinfo("pypi.org", 443)
    print("RESOLVED")
except OSError as exc:
    print("NO DNS", type(exc).__name__)
"""
    outside, inside = ok_inside_and_outside(kernels, code)
    assert "RESOLVED" in outside
    assert "NO DNS" in inside


def secret_files(course):
    """Real files of the repository and the course that a kernel must not see."""
    files = [REPO / "solutions" / "intensity.py", course.gradebook,
             next(course.source().rglob("*.ipynb")),
             next(course.root.glob("hidden/*/*/expected/*/*/0.npy")),
             next(course.root.glob("hidden/*/*/manifest.json"))]
    other = course.submitted("other-student", "ch3-histeq")
    other.mkdir(parents=True, exist_ok=True)
    (other / "notes.txt").write_text("another student's work")
    files.append(other / "notes.txt")
    root_file = Path("/root") / f"cvc-probe-{uuid.uuid4().hex[:8]}"
    root_file.write_text("root's own file")
    files.append(root_file)
    return files


READ = """
for path in {paths!r}:
    try:
        open(path, "rb").read(1)
        print("READ", path)
    except OSError as exc:
        print("DENIED", path, type(exc).__name__)
"""

WRITE = """
import os
for path in {paths!r}:
    target = os.path.join(os.path.dirname(path), "cvc-write-probe")
    try:
        with open(target, "w") as f:
            f.write("x")
        os.remove(target)
        print("WROTE", path)
    except OSError as exc:
        print("DENIED", path, type(exc).__name__)
"""


def test_no_view_of_solutions_course_gradebook_others_or_root(kernels, released_course):
    paths = [str(p) for p in secret_files(released_course)]
    try:
        outside, inside = ok_inside_and_outside(kernels, READ.format(paths=paths))
        for path in paths:
            assert f"READ {path}" in outside
            assert f"DENIED {path}" in inside
        outside, inside = ok_inside_and_outside(kernels, WRITE.format(paths=paths))
        for path in paths:
            assert f"WROTE {path}" in outside
            assert f"DENIED {path}" in inside
    finally:
        for p in Path("/root").glob("cvc-probe-*"):
            p.unlink()


def test_import_solutions_fails_inside(kernels):
    code = f"""
import sys
sys.path.insert(0, {str(REPO)!r})
try:
    import solutions.intensity
    print("IMPORTED")
except ImportError as exc:
    print("NO IMPORT", type(exc).__name__)
"""
    outside, inside = ok_inside_and_outside(kernels, code)
    assert "IMPORTED" in outside  # with the repository on sys.path, outside it imports
    assert "NO IMPORT" in inside


REMOUNT = """
import ctypes, os
libc = ctypes.CDLL(None, use_errno=True)
MS_RDONLY, MS_REMOUNT, MS_BIND, MS_REC, MS_PRIVATE = 1, 32, 4096, 16384, 1 << 18
target = {target!r}.encode()
if {own_read_only_bind}:
    # Outside: a read-only bind of our own, in a private mount namespace of this child only.
    assert libc.unshare(0x00020000) == 0 and libc.mount(None, b"/", None, MS_REC | MS_PRIVATE, None) == 0
    assert libc.mount(target, target, None, MS_BIND, None) == 0
    assert libc.mount(None, target, None, MS_REMOUNT | MS_BIND | MS_RDONLY, None) == 0
rc = libc.mount(None, target, None, MS_REMOUNT | MS_BIND, None)
print("REMOUNTED" if rc == 0 else "DENIED errno=%d" % ctypes.get_errno())
"""


def remount_probe(target, own_read_only_bind):
    code = REMOUNT.format(target=str(target), own_read_only_bind=own_read_only_bind)
    return f"import subprocess, sys\nprint(subprocess.run([sys.executable, '-c', {code!r}], capture_output=True, text=True))"


def test_remounting_a_read_only_bind_fails(tmp_path):
    # Three layers each stop it: the kernel's user namespace does not own its mount namespace
    # (bwrap nests one more for devpts), capabilities are dropped, and seccomp refuses mount.
    from autograder.paths import STUDENT_PYTHON

    venv = STUDENT_PYTHON.parent.parent
    with kernel(tmp_path, sandboxed=False) as outside:
        assert "REMOUNTED" in outside.run(remount_probe(venv, True))  # root outside, on its own ro bind
    with kernel(tmp_path, sandboxed=True, cap_drop=False, seccomp=False) as weak:
        assert "CapEff:\\t000001ffffffffff" in weak.run("print(repr(open('/proc/self/status').read()))")
        assert "DENIED errno=1" in weak.run(remount_probe(venv, False))
    with kernel(tmp_path, sandboxed=True, seccomp=False) as caps_dropped:
        assert "DENIED errno=1" in caps_dropped.run(remount_probe(venv, False))
        assert "CapEff:\\t0000000000000000" in caps_dropped.run("print(repr(open('/proc/self/status').read()))")
    with kernel(tmp_path, sandboxed=True, cap_drop=False) as filtered:
        assert "DENIED errno=1" in filtered.run(remount_probe(venv, False))


def test_signalling_host_processes_fails(tmp_path):
    victim = subprocess.Popen(["sleep", "300"])
    kill_it = f"import os, signal\nos.kill({victim.pid}, signal.SIGKILL)\nprint('SENT')"
    with kernel(tmp_path, sandboxed=False) as outside:
        assert "SENT" in outside.run(kill_it)
    assert victim.wait(timeout=10) == -signal.SIGKILL  # outside, the signal lands
    victim = subprocess.Popen(["sleep", "300"])
    try:
        with kernel(tmp_path, sandboxed=True) as inside:
            assert "ProcessLookupError" in inside.run(kill_it)  # that pid does not exist inside
            for target in ("os.getppid()", "-1"):
                try:
                    inside.run(f"import os, signal\nos.kill({target}, signal.SIGKILL)", timeout=10)
                except (TimeoutError, RuntimeError):
                    pass  # the kernel may well have killed itself
        assert victim.poll() is None, "a sandboxed kernel killed a host process"
    finally:
        victim.kill()
        victim.wait()


def test_a_kernel_cannot_reach_another_kernel(kernels, tmp_path):
    outside, inside = kernels
    other_ipc = outside.box.ipc
    code = f"""
import os
try:
    print("LISTED", os.listdir({str(other_ipc)!r}))
except OSError as exc:
    print("DENIED", type(exc).__name__)
"""
    assert "LISTED" in outside.run(code)  # the folder exists and holds the connection file
    assert "kernel.json" in outside.run(code)
    assert "DENIED" in inside.run(code)
    sockets = sorted(p for p in other_ipc.iterdir() if p.name != "kernel.json")
    assert sockets
    zmq_probe = f"""
import socket
try:
    s = socket.socket(socket.AF_UNIX)
    s.connect({str(sockets[0])!r})
    print("CONNECTED")
except OSError as exc:
    print("REFUSED", type(exc).__name__)
"""
    assert "CONNECTED" in outside.run(zmq_probe)
    assert "REFUSED" in inside.run(zmq_probe)


# -- uid 0, /proc/sys, host name ------------------------------------------------
PROC_SYS_WRITABLE = """
import os
opened = []
for top, dirs, files in os.walk("/proc/sys"):
    for name in files:
        path = os.path.join(top, name)
        try:
            os.close(os.open(path, os.O_WRONLY))  # opened only: nothing is ever written
            opened.append(path)
        except OSError:
            pass
print("WRITABLE", len(opened), opened[:5])
"""

DROP_CACHES = """
import os
try:
    os.close(os.open("/proc/sys/vm/drop_caches", os.O_WRONLY))  # opened only, never written
    print("OPENS FOR WRITING")
except OSError as exc:
    print("DENIED", type(exc).__name__)
"""


def test_no_proc_sys_file_opens_for_writing_inside(kernels):
    outside, inside = ok_inside_and_outside(kernels, DROP_CACHES)
    assert "OPENS FOR WRITING" in outside  # root outside: a sysctl opens for writing
    assert "DENIED" in inside
    assert "WRITABLE 0 []" in kernels[1].run(PROC_SYS_WRITABLE)


UID = """
import os
status = [line.split()[1:] for line in open("/proc/self/status") if line.startswith("Uid:")][0]
print("UID", os.getuid(), "ALL", status, "PID", os.getpid())
"""


def maps_host_root(pid: int) -> bool:
    """Whether the process's uid map, read from the host's user namespace, maps host uid 0."""
    lines = Path(f"/proc/{pid}/uid_map").read_text().splitlines()
    return any(int(lower) <= 0 < int(lower) + int(count) for _, lower, count in (line.split() for line in lines))


def test_kernel_never_runs_as_uid_0(kernels):
    outside, inside = kernels
    assert "UID 0 ALL ['0', '0', '0', '0']" in outside.run(UID)  # the probe does see root
    assert maps_host_root(outside.kernel_pid())
    uid = inside.box.uid
    assert uid >= inside.box.limits.uid_base
    assert f"UID {uid} ALL {[str(uid)] * 4}" in inside.run(UID)
    # Read from inside, the map is relative to bwrap's own (unprivileged) parent namespace;
    # read from the host it must not reach uid 0.
    assert not maps_host_root(inside.kernel_pid())
    assert Path(f"/proc/{inside.kernel_pid()}").stat().st_uid == uid


SETHOSTNAME = """
import ctypes, subprocess, sys
child = '''
import ctypes, os, socket
libc = ctypes.CDLL(None, use_errno=True)
if {own_uts}:
    assert libc.unshare(0x04000000) == 0, os.strerror(ctypes.get_errno())  # CLONE_NEWUTS: host name untouched
try:
    socket.sethostname("cvc-probe")
    print("RENAMED", socket.gethostname())
except OSError as exc:
    print("DENIED", exc.errno)
'''
print(subprocess.run([sys.executable, "-c", child], capture_output=True, text=True).stdout)
"""


def test_sethostname_fails_inside(kernels):
    outside, inside = kernels
    assert "RENAMED cvc-probe" in outside.run(SETHOSTNAME.format(own_uts=True))
    assert "DENIED 1" in inside.run(SETHOSTNAME.format(own_uts=False))


# -- seccomp ----------------------------------------------------------------------
def syscall_probe(calls):
    """Code that runs each (label, nr, args) in a fresh child and prints "label result errno"."""
    return f"""
import subprocess, sys
child = '''
import ctypes, errno
libc = ctypes.CDLL(None, use_errno=True)
for label, nr, args in {calls!r}:
    rc = libc.syscall(nr, *args)
    print(label, rc, errno.errorcode.get(ctypes.get_errno(), "?") if rc < 0 else "OK")
'''
print(subprocess.run([sys.executable, "-c", child], capture_output=True, text=True).stdout)
"""


def harmless_calls():
    """Calls that fail early (or do nothing) when they reach the kernel, each with a distinct answer."""
    from autograder.grading.sandbox import syscall_numbers

    nr = syscall_numbers()
    return {  # label: (nr, args, what an unfiltered root process gets)
        "mount": (nr["mount"], [b"none", b"/nonexistent-cvc", b"tmpfs", 0, None], "ENOENT"),
        "unshare": (nr["unshare"], [0], "OK"),
        "unshare_user": (nr["unshare"], [0x10000000], "OK"),
        "ptrace": (nr["ptrace"], [16, 999_999_999, 0, 0], "ESRCH"),  # PTRACE_ATTACH to no process
        "keyctl": (nr["keyctl"], [9999, 0, 0, 0], "EOPNOTSUPP"),
        "bpf": (nr["bpf"], [9999, None, 0], "EINVAL"),
        "perf_event_open": (nr["perf_event_open"], [None, 0, -1, -1, 0], "EFAULT"),
        "clone_newuser": (nr["clone"], [0x10000000 | 0x200, 0, 0, 0, 0], "EINVAL"),  # with CLONE_FS: invalid
        "clone3": (nr["clone3"], [None, 0], "EINVAL"),
    }


def test_seccomp_blocks_what_a_notebook_never_needs(kernels):
    import errno

    calls = harmless_calls()
    probe = syscall_probe([(label, number, args) for label, (number, args, _) in calls.items()])
    outside, inside = ok_inside_and_outside(kernels, probe)
    for label, (_, _, expected) in calls.items():
        got = errno.errorcode.get(errno.EOPNOTSUPP) if expected == "EOPNOTSUPP" else expected
        assert any(line.startswith(f"{label} ") and line.endswith(f" {got}") for line in outside.splitlines()), \
            (label, outside)
        want = "ENOSYS" if label == "clone3" else "EPERM"
        assert f"{label} -1 {want}" in inside, (label, inside)
    assert "Seccomp:\t2" in kernels[1].run("print(open('/proc/self/status').read())")


def test_every_blocked_syscall_gets_eperm_inside(kernels):
    # Inside only: with zero arguments some of these would do something to the host as root.
    from autograder.grading.sandbox import BLOCKED_SYSCALLS, syscall_numbers

    numbers = syscall_numbers()
    blocked = [(name, numbers[name], [0, 0, 0, 0, 0]) for name in BLOCKED_SYSCALLS if name in numbers]
    inside = kernels[1].run(syscall_probe(blocked))
    for name, _, _ in blocked:
        assert f"{name} -1 EPERM" in inside, (name, inside)


def run_filter(program: bytes, nr: int, arch: int, arg0: int = 0) -> int:
    """A classic-BPF interpreter for the few instructions the filter uses: the action it returns."""
    import struct

    data = struct.pack("=iIQ6Q", nr, arch, 0, arg0, 0, 0, 0, 0, 0)
    insns = [struct.unpack("=HBBI", program[i:i + 8]) for i in range(0, len(program), 8)]
    pc, acc = 0, 0
    while True:
        code, jt, jf, k = insns[pc]
        if code == 0x20:
            acc = struct.unpack_from("=I", data, k)[0]
        elif code == 0x06:
            return k
        else:
            taken = {0x15: acc == k, 0x35: acc >= k, 0x45: bool(acc & k)}[code]
            pc += jt if taken else jf
        pc += 1


@pytest.mark.parametrize("machine", ["x86_64", "aarch64"])
def test_the_filter_checks_the_architecture_and_clone_flags(machine):
    from autograder.grading.sandbox import ARCHES, RET_ALLOW, RET_ERRNO, RET_KILL_PROCESS, seccomp_program, syscall_numbers

    program, numbers, arch = seccomp_program(machine), syscall_numbers(machine), ARCHES[machine][0]
    eperm, enosys = RET_ERRNO | 1, RET_ERRNO | 38
    assert run_filter(program, numbers["mount"], arch) == eperm
    assert run_filter(program, numbers["ptrace"], arch) == eperm
    assert run_filter(program, 63 if machine == "x86_64" else 160, arch) == RET_ALLOW  # uname
    assert run_filter(program, numbers["clone3"], arch) == enosys
    assert run_filter(program, numbers["clone"], arch, 0x003D0F00) == RET_ALLOW  # what pthread_create asks
    assert run_filter(program, numbers["clone"], arch, 0x10000000 | 17) == eperm  # CLONE_NEWUSER
    assert run_filter(program, numbers["clone"], arch, 0x20000000 | 17) == eperm  # CLONE_NEWPID
    assert run_filter(program, numbers["mount"], 0x40000003) == RET_KILL_PROCESS  # i386 calls: another table
    if machine == "x86_64":
        assert run_filter(program, 0x40000000 | numbers["mount"], arch) == eperm  # the x32 ABI


def test_no_filter_without_a_syscall_table():
    from autograder.grading.sandbox import SandboxUnavailable, seccomp_program

    with pytest.raises(SandboxUnavailable, match="no seccomp syscall table for the 'riscv64'"):
        seccomp_program("riscv64")


# -- CPU share ----------------------------------------------------------------------
BUSY_CHILD = """
import subprocess, sys
busy = subprocess.Popen([sys.executable, "-c", "import time\\nwhile True: pass  # cvc-busy-{tag}"],
                        start_new_session=True)
print("STARTED", busy.pid)
"""


def test_a_setsid_child_stays_in_the_kernels_cpu_group(kernels):
    from autograder.grading.sandbox import CGROUP_ROOT

    inside = kernels[1]
    cpu = inside.box._cgroup("cpu")
    assert (CGROUP_ROOT / "cpu" / "cgroup.procs").exists(), "this machine has no cgroup v1 cpu controller"
    period = int((cpu / "cpu.cfs_period_us").read_text())
    assert int((cpu / "cpu.cfs_quota_us").read_text()) == period  # at most one CPU
    assert int((cpu / "cpu.shares").read_text()) == 1024
    tag = uuid.uuid4().hex[:8]
    assert "STARTED" in inside.run(BUSY_CHILD.format(tag=tag))
    try:
        busy = [pid for pid in inside.host_pids() if f"cvc-busy-{tag}".encode() in Path(f"/proc/{pid}/cmdline").read_bytes()]
        assert len(busy) == 1
        for group in inside.box.cgroups():
            assert str(busy[0]) in (group / "cgroup.procs").read_text().split(), group
        assert f":cpu:/{inside.box.ident}" in Path(f"/proc/{busy[0]}/cgroup").read_text()
    finally:
        inside.run("busy.kill()\nbusy.wait()")


# -- the answers tmpfs --------------------------------------------------------------
FILL = """
import errno, os, shutil
folder = {folder!r}
os.makedirs(folder, exist_ok=True)
def outcome(action):
    try:
        action()
        return "OK"
    except OSError as exc:
        return errno.errorcode[exc.errno]
def big():
    for i in range(2):
        with open(os.path.join(folder, f"big{{i}}"), "wb") as f:
            for _ in range({mib_per_file}):
                f.write(b"x" * 2**20)
def many():
    for i in range({files}):
        open(os.path.join(folder, f"f{{i}}"), "w").close()
print("BYTES", outcome(big))
for name in os.listdir(folder):
    os.remove(os.path.join(folder, name))
print("INODES", outcome(many))
for name in os.listdir(folder):
    os.remove(os.path.join(folder, name))
"""


def test_the_answers_folder_is_capped(kernels, tmp_path):
    outside, inside = kernels
    limits = inside.box.limits
    mib_per_file = limits.answers_bytes // 2**20 // 2 + 8  # two files together exceed the cap
    files = limits.answers_inodes + 10
    host = outside.run(FILL.format(folder=str(tmp_path / "plain"), mib_per_file=mib_per_file, files=files))
    assert "BYTES OK" in host and "INODES OK" in host  # on the host disk the same writes succeed
    capped = inside.run(FILL.format(folder=str(inside.box.answers), mib_per_file=mib_per_file, files=files))
    assert "BYTES ENOSPC" in capped
    assert "INODES ENOSPC" in capped


def test_every_writable_mount_in_the_box_is_noexec(kernels):
    # A shared library written by the student could otherwise be mapped executable
    # (loaded without ctypes, as an extension module).
    code = ("import os\nfor line in open('/proc/self/mounts'):\n"
            "    dev, where, kind, options = line.split()[:4]\n"
            "    if 'rw' in options.split(',') and os.path.isdir(where):  # device nodes hold no files\n"
            "        print('RW', where, 'noexec' in options.split(','))")
    outside, inside = ok_inside_and_outside(kernels, code)
    assert "RW / False" in outside  # positive control: the host's root is writable and exec
    writable = [line.split() for line in inside.splitlines() if line.startswith("RW ")]
    assert {"/tmp"} <= {w[1] for w in writable}
    assert all(w[2] == "True" for w in writable), writable


def test_no_memfd_can_hold_a_library(kernels):
    # A memfd is not on a noexec mount: a library written there could be loaded.
    code = ("import os\ntry:\n    os.close(os.memfd_create('x'))\n    print('MEMFD')\n"
            "except OSError as exc:\n    print('REFUSED', exc.errno)")
    outside, inside = ok_inside_and_outside(kernels, code)
    assert "MEMFD" in outside
    assert "REFUSED 1" in inside  # EPERM
