"""``report``: one HTML page per assignment with PNG plots, for the instructor.

``COURSE/reports/<assignment>/index.html`` shows the score distribution, each
exercise's mean score and failure rate, the most common failure messages (each
tied to its notebook and exercise), the recorded incidents grouped by their
:class:`~autograder.formats.record.Kind`, a table of every student (score,
autograded and hand points, hand grades pending, reasons) and how many hand
grades are still to do. It reads the gradebook and the grading records only.

Plots use matplotlib's object API (:class:`matplotlib.figure.Figure`, saved
with ``savefig``), never pyplot's global state; counts have integer axes, and a
plot with nothing to show is left out and said so in words.
"""
from __future__ import annotations

import argparse
import textwrap
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator
from nbgrader.api import Gradebook

from autograder.formats import record as records
from autograder.formats.record import WHOLE_SUBMISSION, Kind, Reason
from autograder.grading.grade import students
from autograder.paths import Course
from autograder.reporting.feedback import ENV
from autograder.reporting.names import ExerciseName, exercise_names, name_of
from autograder.reporting.standing import Standing, read_standing

LABEL_WIDTH = 34  # characters per line of a wrapped axis label


@dataclass(frozen=True)
class Incident:
    student: str
    notebook: str  # "whole submission" for reasons about all of it
    text: str


@dataclass
class Summary:
    standings: dict[str, Standing] = field(default_factory=dict)
    reasons: dict[str, list[Reason]] = field(default_factory=dict)
    names: dict[tuple[str, str], ExerciseName] = field(default_factory=dict)  # (notebook, test id) -> name
    exercises: dict[tuple[str, str], list] = field(default_factory=dict)  # -> [(score, max, passed all)]
    messages: Counter = field(default_factory=Counter)  # (notebook, test id, message) -> failed cases
    incidents: dict[Kind, list[Incident]] = field(default_factory=dict)
    order: dict[tuple[str, str], int] = field(default_factory=dict)  # -> position in its notebook

    def exercise_keys(self) -> list[tuple[str, str]]:
        """The exercises by notebook, then in the notebook's own order."""
        return sorted(self.exercises, key=lambda k: (k[0], self.order.get(k, len(self.order)), k[1]))

    @property
    def kinds(self) -> Counter:
        return Counter({kind: len(items) for kind, items in self.incidents.items()})

    def label(self, key: tuple[str, str]) -> str:
        """Plain text for a plot: ``histogram_equalisation · Part B · equalize_histogram``."""
        return f"{key[0]} · {self.names.get(key, ExerciseName(key[1])).text}"


def add_record(s: Summary, record: records.GradingRecord, names_of) -> None:
    """Fold one submission's record in: its incidents by kind, its tests, its failed cases."""
    s.reasons[record.student] = record.reasons()
    for notebook, nb in record.notebooks.items():
        where = "whole submission" if notebook == WHOLE_SUBMISSION else notebook
        for reason in nb.reasons:
            s.incidents.setdefault(reason.kind, []).append(Incident(record.student, where, reason.text))
        names = names_of(notebook)
        for test_id, test in nb.tests.items():
            key = (notebook, test_id)
            s.names[key] = name_of(names, test_id)
            s.order[key] = list(names).index(test_id) if test_id in names else len(names)
            s.exercises.setdefault(key, []).append((test.score, test.max, test.passed == test.total))
            for case in test.cases:
                if not case.passed:
                    s.messages[(notebook, test_id, case.message)] += 1


def summarise(course: Course, assignment: str, names: list[str], db_url=None) -> Summary:
    s = Summary()
    cache: dict[str, dict] = {}

    def names_of(notebook):
        if notebook not in cache:
            cache[notebook] = exercise_names(course, assignment, notebook)
        return cache[notebook]

    with Gradebook(db_url or course.db_url) as gb:
        for name in names:
            s.standings[name] = read_standing(gb, assignment, name)
    for name in names:
        add_record(s, records.read(course, assignment, name), names_of)
    s.incidents = {k: s.incidents[k] for k in Kind if k in s.incidents}  # the enum's order
    return s


# --- plots -------------------------------------------------------------------

def _wrap(text: str) -> str:
    return "\n".join(textwrap.wrap(text, LABEL_WIDTH, max_lines=3, placeholder="…")) or text


def score_figure(percent: list[float]) -> Figure:
    fig = Figure(figsize=(6, 3), layout="constrained")
    ax = fig.add_subplot()
    ax.hist(percent, bins=[i * 10 for i in range(11)], color="0.3", edgecolor="white")
    ax.set_xlabel("autograded score (%)")
    ax.set_ylabel("students")
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    return fig


def exercise_figure(labels: list[str], means: list[float], fails: list[float]) -> Figure | None:
    if not labels:
        return None
    wrapped = [_wrap(t) for t in labels]
    fig = Figure(figsize=(10, 0.6 * len(labels) + 1.2), layout="constrained")
    left, right = fig.subplots(1, 2, sharey=True)
    left.barh(wrapped, means, color="0.3")
    left.set_xlabel("mean score (%)")
    left.set_xlim(0, 100)
    left.invert_yaxis()
    right.barh(wrapped, fails, color="#a40e26")
    right.set_xlabel("failure rate (% not fully correct)")
    right.set_xlim(0, 100)
    right.tick_params(axis="y", left=False, labelleft=False)
    return fig


def count_figure(labels: list[str], counts: list[int], xlabel: str, color: str) -> Figure | None:
    """Horizontal bars of counts, with an integer axis; None when every count is 0."""
    if not any(counts):
        return None
    wrapped = [_wrap(t) for t in labels]
    fig = Figure(figsize=(8, 0.6 * len(labels) + 1.2), layout="constrained")
    ax = fig.add_subplot()
    ax.barh(wrapped, counts, color=color)
    ax.invert_yaxis()
    ax.set_xlabel(xlabel)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    return fig


def incident_figure(kinds: Counter) -> Figure | None:
    """The recorded incidents by kind (only the kinds that occurred); None if there were none."""
    shown = [k for k in Kind if kinds.get(k)]
    return count_figure([k.value for k in shown], [kinds[k] for k in shown], "recorded reasons", "#a40e26")


def message_figure(s: Summary, top: int = 8) -> Figure | None:
    common = s.messages.most_common(top)
    labels = [f"{s.label((nb, tid))}: {message}" for (nb, tid, message), _ in common]
    return count_figure(labels, [c for _, c in common], "failed cases", "0.3")


def _save(fig: Figure, path: Path) -> str:
    fig.savefig(path, dpi=100)
    return path.name


def write(course: Course, assignment: str, db_url=None) -> Path:
    names = students(course, assignment)
    s = summarise(course, assignment, names, db_url)
    out = course.root / "reports" / assignment
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("*.png"):  # a plot left out this time must not linger from the last run
        old.unlink()
    figures = []

    def add(fig, png, title, alt):
        if fig is not None:
            figures.append({"title": title, "png": _save(fig, out / png), "alt": alt})

    percent = [100 * st.auto / st.auto_max if st.auto_max else 0 for st in s.standings.values()]
    add(score_figure(percent), "scores.png", "Score distribution",
        f"A histogram of the autograded scores of {len(names)} students in 10 % bins.")
    keys = s.exercise_keys()
    means = [100 * sum(x[0] for x in s.exercises[k]) / max(1e-9, sum(x[1] for x in s.exercises[k])) for k in keys]
    fails = [100 * sum(not x[2] for x in s.exercises[k]) / len(s.exercises[k]) for k in keys]
    add(exercise_figure([s.label(k) for k in keys], means, fails), "exercises.png", "Exercises",
        "Two bar charts, one bar per exercise: the mean score and the share of students who did not pass every case.")
    add(message_figure(s), "messages.png", "Most common failure messages",
        "A bar chart of the most frequent messages of failed hidden cases, each with its notebook and exercise.")
    add(incident_figure(s.kinds), "incidents.png", "Incidents",
        "A bar chart counting the recorded reasons of each kind that occurred.")

    messages = [{"notebook": nb, "name": s.names.get((nb, tid), ExerciseName(tid)), "message": m, "count": c}
                for (nb, tid, m), c in s.messages.most_common()]
    rows = [{"student": n, "standing": s.standings[n], "reasons": s.reasons.get(n, [])} for n in names]
    pending = [st.pending for st in s.standings.values()]
    page = ENV.get_template("report.html.j2").render(
        assignment=assignment, students=rows, figures=figures, messages=messages,
        incidents=list(s.incidents.items()), pending_total=sum(pending),
        pending_submissions=sum(p > 0 for p in pending))
    index = out / "index.html"
    index.write_text(page)
    return index


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    print(f"report: {write(course, args.assignment, args.db)}")


# The command reads or writes the gradebook: the CLI gives it --db.
USES_GRADEBOOK = True


def add_parser(sub):
    p = sub.add_parser("report", help="write an HTML grading report with plots", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("assignment")
    p.set_defaults(run=run)
    return p
