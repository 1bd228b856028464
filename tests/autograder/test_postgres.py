"""The gradebook on a real PostgreSQL server gives the same grades as SQLite.

The module starts its own throw-away server (``initdb`` + ``postgres`` as the
``postgres`` user, on a free loopback port), gives each test database a unique
name, and stops the server afterwards.
"""
from __future__ import annotations

import os
import pwd
import re
import shutil
import socket
import subprocess
import tempfile
import time
import uuid
from pathlib import Path

import psycopg
import pytest
from nbgrader.api import Gradebook
from psycopg import sql

from autograder.grading.grade import result_of
from autograder.paths import Course

from ..conftest import run_autograder

pytestmark = pytest.mark.xdist_group("postgres")
ASSIGNMENT = "ch3-histeq"
# The submission built to hang is left out: it only costs a timeout per run.
STUDENTS = ["blank", "invalid-json", "mutant", "mutant-test-deleted", "mutant-test-edited", "perfect"]
READY_WITHIN = 60  # seconds to wait for the server to accept connections (a bound, not a check)


def pg_binary(name: str) -> str:
    """``name`` from the newest /usr/lib/postgresql/<version>/bin/ (Debian's layout)."""
    found = sorted(Path("/usr/lib/postgresql").glob(f"*/bin/{name}"),
                   key=lambda p: [int(x) for x in re.findall(r"\d+", p.parts[-3])])
    assert found, f"no {name} under /usr/lib/postgresql/*/bin/: is Debian's postgresql installed (scripts/env.sh)?"
    return str(found[-1])


def as_postgres(*cmd, cwd, **kwargs):
    """initdb and postgres refuse to run as root."""
    return ["runuser", "-u", "postgres", "--", *map(str, cmd)], {"cwd": cwd, **kwargs}


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def connect(port: int, dbname: str = "postgres"):
    return psycopg.connect(host="127.0.0.1", port=port, user="postgres", dbname=dbname,
                           connect_timeout=5, autocommit=True)


def start_server(root: Path, data: Path, sockets: Path, log: Path):
    """Start postgres on a free port; return (process, port) once it accepts connections."""
    for _ in range(3):  # another process may take the port between free_port() and bind
        port = free_port()
        cmd, kw = as_postgres(pg_binary("postgres"), "-D", data, "-k", sockets, "-p", port,
                              "-c", "listen_addresses=127.0.0.1", "-c", "fsync=off", cwd=root)
        with open(log, "ab") as out:
            proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, **kw)
        deadline = time.monotonic() + READY_WITHIN
        while proc.poll() is None and time.monotonic() < deadline:
            try:
                with connect(port) as conn:
                    conn.execute("SELECT 1")
                return proc, port
            except psycopg.OperationalError:
                time.sleep(0.2)
        if proc.poll() is None:
            proc.kill()
            proc.wait()
            break
    raise AssertionError(f"postgres did not start:\n{log.read_text()[-3000:]}")


@pytest.fixture(scope="module")
def postgres_server():
    """A private PostgreSQL cluster: yields its port; stopped and removed afterwards."""
    pw = pwd.getpwnam("postgres")
    # Not under pytest's tmp_path: that is 0700 root and the postgres user could not enter it.
    root = Path(tempfile.mkdtemp(prefix="cvc-pg-"))
    proc = None
    try:
        data, sockets, log = root / "data", root / "sockets", root / "postgres.log"
        sockets.mkdir()
        for path in (root, sockets):
            os.chown(path, pw.pw_uid, pw.pw_gid)
        cmd, kw = as_postgres(pg_binary("initdb"), "-D", data, "-A", "trust", "-U", "postgres",
                              "-E", "UTF8", "--no-sync", cwd=root)
        init = subprocess.run(cmd, capture_output=True, text=True, **kw)
        assert init.returncode == 0, f"initdb failed:\n{init.stdout}\n{init.stderr}"
        proc, port = start_server(root, data, sockets, log)
        yield port
    finally:
        if proc is not None:
            cmd, kw = as_postgres(pg_binary("pg_ctl"), "stop", "-D", root / "data", "-m", "fast", "-w",
                                  cwd=root)
            subprocess.run(cmd, capture_output=True, **kw)
            try:
                proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        shutil.rmtree(root, ignore_errors=True)


def new_database(port: int) -> str:
    """A database with a name no other worker or test uses; returns its SQLAlchemy URL."""
    name = f"cvc_{os.getpid()}_{uuid.uuid4().hex[:12]}"
    with connect(port) as conn:
        conn.execute(sql.SQL("CREATE DATABASE {}").format(sql.Identifier(name)))
    return f"postgresql+psycopg://postgres@127.0.0.1:{port}/{name}"


@pytest.fixture(scope="module")
def course(tmp_path_factory) -> Course:
    """A course of its own: releasing again must not touch the shared released_course."""
    course = Course.at(tmp_path_factory.mktemp("pg-course"))
    run_autograder("build", ASSIGNMENT, course=course)
    run_autograder("release", ASSIGNMENT, course=course)
    return course


@pytest.fixture(scope="module")
def graded_both_ways(course, postgres_server):
    """The sample class graded into SQLite and into PostgreSQL; returns the PostgreSQL URL."""
    url = new_database(postgres_server)
    run_autograder("release", ASSIGNMENT, "--db", url, course=course)
    run_autograder("sample-class", ASSIGNMENT, course=course)
    students = sum([["--student", s] for s in STUDENTS], [])
    run_autograder("grade", ASSIGNMENT, *students, "--profile", "fast", "--quiet", "--db", url, course=course)
    run_autograder("grade", ASSIGNMENT, *students, "--profile", "fast", "--quiet", course=course)
    return url


def cell_grades(db_url: str, student: str) -> dict:
    with Gradebook(db_url) as gb:
        submission = gb.find_submission(ASSIGNMENT, student)
        return {(nb.name, g.name): (g.score, g.max_score, g.needs_manual_grade)
                for nb in submission.notebooks for g in nb.grades}


def test_postgres_gradebook_matches_sqlite(course, graded_both_ways):
    pg_url = graded_both_ways
    assert pg_url.startswith("postgresql+psycopg://")
    for student in STUDENTS:
        pg = result_of(course, ASSIGNMENT, student, pg_url)
        lite = result_of(course, ASSIGNMENT, student)
        assert "not in the gradebook" not in pg.reasons, student
        assert (pg.auto_score, pg.auto_max, pg.manual_pending) == \
               (lite.auto_score, lite.auto_max, lite.manual_pending), student
        assert cell_grades(pg_url, student) == cell_grades(course.db_url, student), student
    # Not two equally empty gradebooks: the class's known spread is there.
    scores = {s: result_of(course, ASSIGNMENT, s, pg_url).auto_score for s in STUDENTS}
    assert scores["perfect"] == 10
    assert scores["blank"] == scores["invalid-json"] == 0
    assert 0 < scores["mutant"] < 10


def test_grades_are_rows_in_the_postgres_server(graded_both_ways, postgres_server):
    dbname = graded_both_ways.rsplit("/", 1)[1]
    with connect(postgres_server, dbname) as conn:
        students = {r[0] for r in conn.execute("SELECT student_id FROM submitted_assignment")}
        due = conn.execute("SELECT duedate FROM assignment WHERE name = %s", [ASSIGNMENT]).fetchone()
    assert students == set(STUDENTS)
    assert due is not None and due[0] is not None  # release --db stored the due date there too


def test_grade_on_an_empty_postgres_gradebook_asks_for_release(course, graded_both_ways, postgres_server):
    # Without `release --db`, the assignment and its cells are not in that gradebook.
    url = new_database(postgres_server)
    proc = run_autograder("grade", ASSIGNMENT, "--student", "blank", "--profile", "fast", "--quiet",
                          "--db", url, course=course, check=False)
    assert proc.returncode != 0
    assert f"No assignment with ID '{ASSIGNMENT}' exists in the database" in proc.stderr
