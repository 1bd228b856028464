"""``grading.late.PerDayPenalty``: the plugin alone, then inside nbgrader's own AssignLatePenalties."""
from __future__ import annotations

import os
import shutil
import sys
from datetime import datetime, timedelta

import pytest
from nbformat.v4 import new_notebook
from nbgrader.api import Gradebook
from nbgrader.preprocessors import AssignLatePenalties

from autograder.grading.late import PerDayPenalty

DAY = 86400


@pytest.fixture
def plugin():
    return PerDayPenalty()


def test_on_time_costs_nothing(plugin):
    assert plugin.late_submission_penalty("s", 10.0, 0) == 0.0


def test_early_costs_nothing(plugin):
    assert plugin.late_submission_penalty("s", 10.0, -DAY) == 0.0


def test_one_second_late_costs_one_day(plugin):
    assert plugin.late_submission_penalty("s", 10.0, 1) == 1.0


def test_exactly_one_day_late_costs_one_day(plugin):
    assert plugin.late_submission_penalty("s", 10.0, DAY) == 1.0


def test_a_day_and_a_second_late_costs_two_days(plugin):
    assert plugin.late_submission_penalty("s", 10.0, DAY + 1) == 2.0


def test_the_penalty_never_exceeds_the_score(plugin):
    assert plugin.late_submission_penalty("s", 7.5, 30 * DAY) == 7.5


def test_a_zero_score_loses_nothing(plugin):
    assert plugin.late_submission_penalty("s", 0.0, 3 * DAY) == 0.0


def test_the_share_per_day_is_configurable():
    assert PerDayPenalty(percent_per_day=25.0).late_submission_penalty("s", 8.0, DAY + 1) == 4.0


def test_the_penalty_is_rounded_to_hundredths(plugin):
    assert plugin.late_submission_penalty("s", 3.333, 1) == 0.33


# -- through nbgrader -------------------------------------------------------------------

DUE = datetime(2026, 1, 10, 12, 0, 0)


@pytest.fixture(scope="module")
def empty_gradebook(tmp_path_factory):
    """A sqlite gradebook with one assignment due at DUE: one notebook, one 10-point test cell."""
    # nbgrader's Gradebook runs the `alembic` executable of our venv (once here: it is slow).
    bindir = os.path.dirname(sys.executable)
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("PATH", bindir + os.pathsep + os.environ.get("PATH", ""))
        path = tmp_path_factory.mktemp("late") / "gradebook.db"
        with Gradebook(f"sqlite:///{path}") as gb:
            gb.add_assignment("a1", duedate=DUE)
            gb.add_notebook("nb", "a1")
            gb.add_grade_cell("check", "nb", "a1", max_score=10, cell_type="code")
    return path


@pytest.fixture
def gradebook(empty_gradebook, tmp_path):
    """A copy of the empty gradebook for this test alone."""
    path = tmp_path / "gradebook.db"
    shutil.copy(empty_gradebook, path)
    return f"sqlite:///{path}"


def penalty_after(url, late_by: timedelta, score=10.0):
    """Hand in ``late_by`` after DUE with ``score``, run AssignLatePenalties: the penalty nbgrader stored."""
    with Gradebook(url) as gb:
        gb.add_student("s")
        gb.add_submission("a1", "s", timestamp=DUE + late_by)
        grade = gb.find_grade("check", "nb", "a1", "s")
        grade.auto_score = score
        gb.db.commit()
    stage = AssignLatePenalties(plugin_class=PerDayPenalty)
    stage.preprocess(new_notebook(), {"nbgrader": {"notebook": "nb", "assignment": "a1", "student": "s",
                                                   "db_url": url}})
    with Gradebook(url) as gb:
        notebook = gb.find_submission_notebook("nb", "a1", "s")
        # nbgrader keeps the raw score and subtracts the penalty when it reports (export, formgrader).
        assert notebook.score == score
        return notebook.late_submission_penalty


def test_nbgrader_stores_no_penalty_on_time(gradebook):
    assert penalty_after(gradebook, timedelta(0)) is None


def test_nbgrader_stores_ten_percent_one_second_late(gradebook):
    assert penalty_after(gradebook, timedelta(seconds=1)) == 1.0


def test_nbgrader_stores_twenty_percent_a_day_and_a_second_late(gradebook):
    assert penalty_after(gradebook, timedelta(days=1, seconds=1)) == 2.0


def test_nbgrader_never_takes_the_score_below_zero(gradebook):
    assert penalty_after(gradebook, timedelta(days=40), score=6.0) == 6.0  # 6 - 6 = 0
