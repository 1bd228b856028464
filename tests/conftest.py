"""Shared fixtures: a course built from the exercises in a temporary folder."""
from __future__ import annotations

import os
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
def released_course(tmp_path_factory) -> Course:
    """exercises/ + solutions/ -> source -> release, in a fresh course folder."""
    course = Course.at(tmp_path_factory.mktemp("course"))
    run_autograder("build", course=course)
    run_autograder("release", course=course)
    return course


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO
