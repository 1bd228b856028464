"""Without bubblewrap, grading refuses (and says how to install it) unless --no-sandbox is given."""
import os
import subprocess
import sys

import pytest

from autograder.paths import REPO

pytestmark = pytest.mark.xdist_group("pipeline")


def grade(course, *extra):
    env = {**os.environ, "PATH": f"{os.path.dirname(sys.executable)}:/usr/bin:/bin"}
    return subprocess.run([sys.executable, "-m", "autograder", "grade", "ch3-histeq", "--student", "someone",
                           "--profile", "fast", "--quiet", "--course", str(course.root),
                           "--bwrap", "/nonexistent/bwrap", *extra],
                          cwd=REPO, env=env, capture_output=True, text=True, timeout=600)


@pytest.fixture
def someone(released_course):
    from autograder.qa.sample_class import release_notebook, write_submission

    write_submission(released_course, "someone", "ch3-histeq", "histogram_equalisation",
                     release_notebook(released_course, "ch3-histeq", "histogram_equalisation"))
    return released_course


def test_grading_refuses_without_bwrap(someone):
    released_course = someone
    proc = grade(released_course)
    assert proc.returncode == 2
    assert "apt-get install -y bubblewrap" in proc.stderr
    assert not released_course.autograded("someone", "ch3-histeq").exists()


def test_no_sandbox_runs_with_a_loud_warning(someone):
    proc = grade(someone, "--no-sandbox")
    assert proc.returncode == 0, proc.stderr
    assert "WARNING: --no-sandbox" in proc.stderr
    assert "[UNSANDBOXED]" in proc.stdout
