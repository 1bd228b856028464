"""Where everything lives: the repository and one nbgrader course directory."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
EXERCISES = REPO / "exercises"
# Code that runs inside the student's kernel: sent as source, never imported by the grader.
IN_KERNEL = REPO / "autograder" / "in_kernel"
STUDENT_PYTHON = REPO / ".venv-student" / "bin" / "python"
DEFAULT_COURSE = REPO / "course"


@dataclass(frozen=True)
class Course:
    """An nbgrader course directory in the standard layout, plus our own folders.

    ``hidden/`` holds the hidden inputs and expected outputs (instructor only);
    ``grading/`` holds the staged submissions, the kernels' boxes while they run
    and the verdicts of each grading run (collected answers never touch the
    course's disk: they travel in memory from the box to scoring).
    """

    root: Path

    @classmethod
    def at(cls, path: str | Path | None) -> "Course":
        return cls(Path(path or DEFAULT_COURSE).resolve())

    @property
    def config_file(self) -> Path:
        return self.root / "nbgrader_config.py"

    @property
    def gradebook(self) -> Path:
        return self.root / "gradebook.db"

    @property
    def db_url(self) -> str:
        return f"sqlite:///{self.gradebook}"

    def source(self, assignment: str = "") -> Path:
        return self.root / "source" / assignment

    def release(self, assignment: str = "") -> Path:
        return self.root / "release" / assignment

    def submitted(self, student: str = "", assignment: str = "") -> Path:
        return self.root / "submitted" / student / assignment

    def autograded(self, student: str = "", assignment: str = "") -> Path:
        return self.root / "autograded" / student / assignment

    def feedback(self, student: str = "", assignment: str = "") -> Path:
        return self.root / "feedback" / student / assignment

    def hidden(self, assignment: str, notebook: str) -> Path:
        return self.root / "hidden" / assignment / notebook

    def staged(self, student: str = "", assignment: str = "") -> Path:
        return self.root / "grading" / "staged" / student / assignment

    def executed(self, student: str = "", assignment: str = "") -> Path:
        return self.root / "grading" / "executed" / student / assignment

    def assignment_settings(self, assignment: str) -> Path:
        """The assignment's own settings as built (its due date), copied from exercises/."""
        return self.root / "assignments" / f"{assignment}.json"

    def built_assignments(self) -> list[str]:
        return sorted(p.name for p in self.source().iterdir() if p.is_dir()) if self.source().exists() else []
