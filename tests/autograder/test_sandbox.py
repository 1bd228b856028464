"""Sandbox probes: each must succeed outside the sandbox first, then fail inside a kernel.

The machine is offline and a mistyped path fails too, so an "it failed inside"
alone proves nothing: every probe runs once in an unsandboxed student kernel
(or in this process) and must succeed there.
"""
import os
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
MS_REMOUNT, MS_BIND = 32, 4096
target = {target!r}.encode()
rc = libc.mount(None, target, None, MS_REMOUNT | MS_BIND, None)
print("REMOUNTED" if rc == 0 else "DENIED errno=%d" % ctypes.get_errno())
"""


def test_remounting_a_read_only_bind_fails(tmp_path):
    # Without --cap-drop ALL, root inside bwrap keeps its capabilities and the remount works.
    from autograder.paths import STUDENT_PYTHON

    code = REMOUNT.format(target=str(STUDENT_PYTHON.parent.parent))
    with kernel(tmp_path, sandboxed=True, cap_drop=False) as weak:
        assert "REMOUNTED" in weak.run(code)
    with kernel(tmp_path, sandboxed=True) as strong:
        out = strong.run(code)
        assert "DENIED" in out
        assert "CapEff:\t0000000000000000" in strong.run("print(open('/proc/self/status').read())")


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
