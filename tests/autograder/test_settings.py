"""One settings object: course config, then profile, then flags; everything from the course."""
from datetime import datetime

from traitlets.config import Config

from autograder.grading.late import due_date
from autograder.nbconfig import course_config, write_config_file
from autograder.paths import Course
from autograder.settings import GradingLimits, GradingSettings


def test_defaults_are_the_traits_defaults():
    assert GradingSettings().cell_timeout == GradingLimits().cell_timeout == 60
    assert all(trait.help for trait in GradingLimits.class_traits(config=True).values())


def test_the_course_config_sets_a_limit():
    config = Config()
    config.GradingLimits.cell_timeout = 123
    assert GradingSettings.from_config(config).cell_timeout == 123


def test_profile_then_flags_override_the_config():
    config = Config()
    config.GradingLimits.cell_timeout = 123
    config.GradingLimits.max_cells = 7
    fast = GradingSettings.from_config(config, "fast")
    assert (fast.cell_timeout, fast.max_cells) == (10, 7)
    assert GradingSettings.from_config(config, "fast", cell_timeout=5, max_cells=None).cell_timeout == 5


def test_the_course_file_is_read_and_kept(tmp_path):
    course = Course.at(tmp_path)
    write_config_file(course)
    with course.config_file.open("a") as f:
        f.write("c.GradingLimits.notebook_timeout = 42\n")
    write_config_file(course)  # a rebuild keeps the instructor's limits
    assert GradingSettings.from_config(course_config(course)).notebook_timeout == 42


def test_due_dates_come_from_the_course(tmp_path):
    course = Course.at(tmp_path)
    course.assignment_settings("a").parent.mkdir(parents=True)
    course.assignment_settings("a").write_text('{"duedate": "2030-01-02T03:04:00+01:00"}')
    assert due_date(course, "a") == datetime(2030, 1, 2, 2, 4)
    assert due_date(course, "not-built") is None
