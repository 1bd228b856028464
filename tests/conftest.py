"""Shared fixtures: a course built from the exercises in a temporary folder."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import settings

from autograder.paths import REPO, Course

settings.register_profile("cvc", deadline=None, max_examples=60)
settings.register_profile("slow", deadline=None, max_examples=10)
settings.load_profile("cvc")

PYTHON = sys.executable


def run_autograder(*args, course: Course | None = None, check=True, timeout=900):
    """Run ``python -m autograder`` as instructors do, with no venv activated."""
    env = {k: v for k, v in os.environ.items() if k != "VIRTUAL_ENV"}
    env["PATH"] = "/usr/bin:/bin"
    cmd = [PYTHON, "-m", "autograder", *args]
    if course is not None:
        cmd += ["--course", str(course.root)]
    proc = subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True, timeout=timeout)
    if check and proc.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


@pytest.fixture(scope="session")
def _pristine_course(tmp_path_factory) -> Course:
    """exercises/ + solutions/ -> source -> release, once per worker; never handed to a test.

    Every course a test gets is a copy of this one, so nothing a module writes
    (submissions, grades, feedback) is seen by another module.
    """
    course = Course.at(tmp_path_factory.mktemp("pristine"))
    run_autograder("build", course=course)
    run_autograder("release", course=course)
    return course


@pytest.fixture(scope="session")
def course_factory(_pristine_course, tmp_path_factory):
    """``course_factory(name)``: a fresh built and released course of one's own.

    A copy of the pristine course (its config finds its root from its own
    location, and the gradebook holds no paths), so a copy costs a second
    instead of a build and a release.
    """
    def make(name: str = "course") -> Course:
        # Keep the path short: the kernels' IPC sockets live under it, and a Unix
        # socket path is limited to 107 bytes (zmq: "File name too long").
        course = Course.at(tmp_path_factory.mktemp(name))
        shutil.rmtree(course.root)
        shutil.copytree(_pristine_course.root, course.root)
        return course

    return make


@pytest.fixture(scope="module")
def released_course(course_factory, request) -> Course:
    """A built and released course for this test module alone (see ``course_factory``)."""
    return course_factory("course")


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO
