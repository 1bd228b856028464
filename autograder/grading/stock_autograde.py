"""nbgrader's own autograde runs our pipeline: one grading path.

Formgrader's "autograde" button and the stock ``nbgrader autograde`` command run
nbgrader's ``Autograde`` converter with the course's config. Its sanitise stage is
:class:`GradeThroughPipeline`: for a submission's first notebook it runs
``python -m autograder grade ASSIGNMENT --student STUDENT`` (the same staging,
sandbox check, kernel, trusted scoring, record and gradebook save as any other
grading run), and every notebook then comes back as that run wrote it. The
converter's own autograde stage is empty: the pipeline has saved the grades.
"""
from __future__ import annotations

import os
import subprocess
import sys

import nbformat
from nbgrader.preprocessors import NbGraderPreprocessor
from traitlets import Integer, Unicode

from autograder.paths import REPO, Course


class PipelineFailed(RuntimeError):
    """``grade`` did not grade the submission; the message says why and what to run."""


class GradeThroughPipeline(NbGraderPreprocessor):
    """Grade the submission with ``python -m autograder grade`` and return its autograded notebook."""

    course_root = Unicode("", help="The course directory.").tag(config=True)
    timeout = Integer(3600, help="Seconds one submission's grading run may take.").tag(config=True)

    def preprocess(self, nb, resources):
        info = resources["nbgrader"]
        course = Course.at(self.course_root)
        folder = course.autograded(info["student"], info["assignment"])
        # nbgrader has just emptied the autograded folder of this submission's
        # notebooks, so none there means this is its first notebook in this run.
        if not any(folder.glob("*.ipynb")):
            self._grade(course, info)
        path = folder / f"{info['notebook']}.ipynb"
        if not path.exists():
            raise PipelineFailed(f"grading produced no {path.name}; run "
                                 f"`python -m autograder grade {info['assignment']} --student {info['student']}`")
        return nbformat.read(path, as_version=4), resources

    def _grade(self, course: Course, info: dict) -> None:
        # "--x=value": an id that starts with "-" stays a value, never an option.
        cmd = [sys.executable, "-m", "autograder", "grade", f"--student={info['student']}",
               f"--course={course.root}", "--quiet"]
        if info.get("db_url") and info["db_url"] != course.db_url:
            cmd += [f"--db={info['db_url']}"]
        cmd += ["--", info["assignment"]]
        env = {k: v for k, v in os.environ.items() if k != "NBGRADER_EXECUTION"}
        proc = subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True, timeout=self.timeout)
        self.log.info("%s\n%s", " ".join(cmd), proc.stdout)
        if proc.returncode != 0:
            raise PipelineFailed(f"`{' '.join(cmd[1:])}` failed (exit {proc.returncode}):\n"
                                 f"{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")


class StockAutogradeRefused(BaseException):
    """nbgrader's own autograde must not read this submission; the message says what to run.

    A BaseException: nbgrader logs and ignores an ``Exception`` from its
    pre-convert hook, while this one stops the run before any notebook is read
    (formgrader shows it as the button's error; the gradebook is untouched).
    """


def preflight(assignment=None, student=None, notebooks=()):
    """``Autograde.pre_convert_hook``: refuse files nbgrader would read unguarded.

    nbgrader opens each submitted notebook and ``timestamp.txt`` itself before any
    preprocessor runs, with a plain ``open``: a FIFO would hang it, a link to a
    device would be read without end, and a broken notebook fails its run. So they
    are checked first, as ``grade`` checks them; ``grade`` handles every such
    submission (as the blank release, with a reason).
    """
    from autograder.grading.grade import Unreadable, _open_dir, notebook_problem_in, read_student_file
    from autograder.settings import GradingSettings

    limits = GradingSettings()
    for path in notebooks:
        folder, name = os.path.split(path)
        problem = None
        try:
            fd = _open_dir(folder)
        except Unreadable as exc:
            problem = f"its folder {exc}"
        else:
            try:
                problem = notebook_problem_in(read_student_file(fd, name, limits.max_notebook_bytes),
                                              limits.max_cells)
                try:
                    read_student_file(fd, "timestamp.txt", 256)
                except Unreadable as exc:
                    if str(exc) != "is missing":
                        problem = f"timestamp.txt {exc}"
            except Unreadable as exc:
                problem = f"{name} {exc}"
            finally:
                os.close(fd)
        if problem:
            raise StockAutogradeRefused(
                f"{folder}: {problem}. nbgrader's own autograde cannot read this submission safely; "
                f"grade it with `python -m autograder grade {assignment} --student <id>`, which grades it "
                "as the blank release and records why.")
