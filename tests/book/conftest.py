"""The built book, shared by every test module of tests/book (built once per pytest worker).

Every book test carries ``pytestmark = pytest.mark.xdist_group("book")``, so with
``--dist loadgroup`` one worker runs them all and the book is built once.
"""
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from autograder.paths import REPO, Course

from ..conftest import run_autograder

BIN = Path(sys.executable).parent


@pytest.fixture(scope="session")
def book_root(tmp_path_factory):
    """A copy of the book's sources with a fresh course beside it.

    The download links point at ``course/release`` next to the book, so the
    copy gets its own release and the repository's ``course/`` (which may hold
    an instructor's gradebook) is never touched.
    """
    root = tmp_path_factory.mktemp("bookroot")
    for name in ("_config.yml", "_toc.yml"):
        shutil.copy(REPO / name, root / name)
    shutil.copytree(REPO / "book", root / "book")
    course = Course.at(root / "course")
    run_autograder("build", course=course)
    run_autograder("release", course=course)
    return root


@pytest.fixture(scope="session")
def course_of_book(book_root):
    return Course.at(book_root / "course")


@pytest.fixture(scope="session")
def built_book(book_root, tmp_path_factory):
    out = tmp_path_factory.mktemp("book")
    # The pages import `solutions` from this checkout (a worktree's, not the editable install's).
    env = {"PATH": f"{BIN}:/usr/bin:/bin", "HOME": str(out), "PYTHONPATH": str(REPO)}
    proc = subprocess.run([str(BIN / "jupyter-book"), "build", str(book_root), "-W", "-n", "--keep-going",
                           "--path-output", str(out)], capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]
    return out / "_build" / "html"
