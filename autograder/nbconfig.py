"""nbgrader configuration: the explicit stage lists, in code.

``course/nbgrader_config.py`` is generated and only calls :func:`configure`,
so formgrader, the CLI and our own API calls all see the same pipeline.
"""
from __future__ import annotations

from dataclasses import dataclass

from nbconvert.preprocessors import ClearMetadataPreprocessor
from nbgrader import preprocessors as nbp
from traitlets.config import Config

from autograder.grading.formgrader_safety import NeutraliseActiveContent
from autograder.grading.kernel import StudentExecute
from autograder.grading.late import PerDayPenalty
from autograder.grading.stock_autograde import GradeThroughPipeline
from autograder.paths import Course
from autograder.grading.sanitise import RebuildFromRelease, ReplayExecuted, StubClearSolutions
from autograder.grading.scoring import TrustedScoring

COURSE_ID = "cv-companion"


@dataclass(frozen=True)
class GradingSettings:
    """Limits and switches of one grading run (the defaults are the normal profile)."""

    cell_timeout: int = 60
    notebook_timeout: int = 900
    case_seconds: float = 10.0
    sandbox: bool = True
    memory_bytes: int = 2 * 1024**3
    max_pids: int = 64
    cpu_seconds: int = 600
    file_bytes: int = 64 * 1024**2
    max_output_bytes: int = 2_000_000
    db_url: str | None = None

    @classmethod
    def profile(cls, name: str, **overrides) -> "GradingSettings":
        """``normal`` for real classes; ``fast`` for tests and hostile batches (short limits)."""
        presets = {
            "normal": {},
            "fast": {"cell_timeout": 10, "notebook_timeout": 90, "case_seconds": 3.0,
                     "memory_bytes": 768 * 1024**2, "cpu_seconds": 120, "file_bytes": 16 * 1024**2,
                     "max_output_bytes": 500_000},
        }
        return cls(**{**presets[name], **overrides})


# Release: nbgrader's own list, with our stub-aware ClearSolutions in its place.
RELEASE_STAGES = [
    nbp.IncludeHeaderFooter, nbp.InstantiateTests, nbp.LockCells, StubClearSolutions,
    nbp.ClearOutput, nbp.CheckCellMetadata, nbp.ComputeChecksums, nbp.SaveCells,
    nbp.ClearHiddenTests, nbp.ClearMarkScheme, nbp.ComputeChecksums, nbp.CheckCellMetadata,
]

# Sanitise: the release's cells and kernelspec are put back first (noting
# what was tampered with), then outputs cleared (pre-filled "passing" outputs
# count for nothing), then nbgrader's own checks and overwrite.
SANITIZE_STAGES = [
    RebuildFromRelease, nbp.ClearOutput, nbp.DeduplicateIds, nbp.OverwriteKernelspec,
    nbp.OverwriteCells, nbp.CheckCellMetadata,
]

# Autograde: run in the student venv and collect answers, then decide every
# test cell's points on the trusted side.
EXECUTE_STAGES = [StudentExecute, TrustedScoring]
# Then make what formgrader will show inert (its formgrade template renders
# markdown without clean_html; see autograder/grading/formgrader_safety.py).
INERT_STAGES = [NeutraliseActiveContent]
# Last, in the one process that writes the gradebook: nbgrader saves the grades.
SAVE_STAGES = [
    nbp.IgnorePattern, ClearMetadataPreprocessor, nbp.LimitOutput, nbp.SaveAutoGrades,
    nbp.AssignLatePenalties, nbp.CheckCellMetadata,
]
# `grade`: kernels run in parallel workers (SANITIZE + EXECUTE + INERT), then one
# process replays their notebooks and is the only one to write the gradebook.
REPLAY_STAGES = [ReplayExecuted] + SAVE_STAGES
# Formgrader's autograde button and stock `nbgrader autograde`: the same pipeline,
# run as `grade` (see autograder/grading/stock_autograde.py).
STOCK_AUTOGRADE_SANITIZE = [GradeThroughPipeline]
STOCK_AUTOGRADE_STAGES: list = []


def configure(c: Config, course: Course, settings: GradingSettings = GradingSettings()) -> Config:
    c.CourseDirectory.root = str(course.root)
    c.CourseDirectory.course_id = COURSE_ID
    c.CourseDirectory.db_url = course.db_url
    c.GenerateAssignment.preprocessors = RELEASE_STAGES
    # formgrader renders submissions with nbconvert: never let a student's HTML or
    # <script> run in the instructor's session.
    c.HTMLExporter.sanitize_html = True
    # Late work: the due date is in the gradebook; see autograder/grading/late.py.
    c.AssignLatePenalties.plugin_class = PerDayPenalty
    c.Autograde.sanitize_preprocessors = STOCK_AUTOGRADE_SANITIZE
    c.Autograde.autograde_preprocessors = STOCK_AUTOGRADE_STAGES
    if settings.db_url:
        c.CourseDirectory.db_url = settings.db_url
    c.StudentExecute.timeout = settings.cell_timeout
    c.StudentExecute.notebook_timeout = settings.notebook_timeout
    c.StudentExecute.case_seconds = settings.case_seconds
    c.StudentExecute.sandbox = settings.sandbox
    c.StudentExecute.memory_bytes = settings.memory_bytes
    c.StudentExecute.max_pids = settings.max_pids
    c.StudentExecute.cpu_seconds = settings.cpu_seconds
    c.StudentExecute.file_bytes = settings.file_bytes
    c.StudentExecute.max_output_bytes = settings.max_output_bytes
    for name in ("StudentExecute", "TrustedScoring", "RebuildFromRelease", "ReplayExecuted",
                 "GradeThroughPipeline"):
        c[name].course_root = str(course.root)
    return c


def make_config(course: Course, settings: GradingSettings = GradingSettings()) -> Config:
    return configure(Config(), course, settings)


CONFIG_FILE = '''\
# Generated by `python -m autograder build`: edit autograder/nbconfig.py instead.
from pathlib import Path

from autograder.nbconfig import configure
from autograder.paths import Course

configure(c, Course.at(Path(__file__).resolve().parent))
'''


def write_config_file(course: Course) -> None:
    course.config_file.write_text(CONFIG_FILE)
