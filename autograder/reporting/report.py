"""``report``: one HTML page per assignment with PNG plots, for the instructor.

``COURSE/reports/<assignment>/index.html`` shows the score distribution, each
exercise's mean score and failure rate, the most common failure messages, and
how often submissions timed out, died, hit a limit, used a banned name or were
tampered with. It reads the gradebook and the grading records only.
"""
from __future__ import annotations

import argparse
import html
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from autograder.formats import record as records  # noqa: E402
from autograder.formats.record import Kind  # noqa: E402
from autograder.grading.grade import result_of, students  # noqa: E402
from autograder.paths import Course  # noqa: E402

@dataclass
class Summary:
    scores: dict = field(default_factory=dict)  # student -> (auto score, auto max)
    exercises: dict = field(default_factory=dict)  # test id -> list of (score, max, passed all)
    messages: Counter = field(default_factory=Counter)
    kinds: Counter = field(default_factory=Counter)


def summarise(course: Course, assignment: str, names: list[str], db_url=None) -> Summary:
    s = Summary()
    for name in names:
        r = result_of(course, assignment, name, db_url)
        s.scores[name] = (r.auto_score, r.auto_max)
        for notebook in records.read(course, assignment, name).notebooks.values():
            for reason in notebook.reasons:
                s.kinds[reason.kind.value] += 1
            for test_id, test in notebook.tests.items():
                s.exercises.setdefault(test_id, []).append((test.score, test.max, test.passed == test.total))
                for case in test.cases:
                    if not case.passed:
                        s.messages[case.message] += 1
    return s


def _save(fig, path: Path) -> str:
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path.name


def write(course: Course, assignment: str, db_url=None) -> Path:
    names = students(course, assignment)
    s = summarise(course, assignment, names, db_url)
    out = course.root / "reports" / assignment
    out.mkdir(parents=True, exist_ok=True)
    figures = []

    fig, ax = plt.subplots(figsize=(6, 3))
    percent = [100 * a / m if m else 0 for a, m in s.scores.values()]
    ax.hist(percent, bins=[i * 10 for i in range(11)], color="0.3", edgecolor="white")
    ax.set_xlabel("autograded score (%)")
    ax.set_ylabel("students")
    figures.append(("Score distribution", _save(fig, out / "scores.png"),
                    f"A histogram of the autograded scores of {len(names)} students in 10 % bins."))

    ids = sorted(s.exercises)
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3))
    means = [100 * sum(x[0] for x in s.exercises[i]) / max(1e-9, sum(x[1] for x in s.exercises[i])) for i in ids]
    fails = [100 * sum(not x[2] for x in s.exercises[i]) / len(s.exercises[i]) for i in ids]
    left.barh(ids, means, color="0.3")
    left.set_xlabel("mean score (%)")
    left.set_xlim(0, 100)
    right.barh(ids, fails, color="#a40e26")
    right.set_xlabel("failure rate (% not fully correct)")
    right.set_xlim(0, 100)
    right.set_yticks([])
    figures.append(("Exercises", _save(fig, out / "exercises.png"),
                    "Two bar charts, one bar per exercise: the mean score and the share of students who did not pass every case."))

    common = s.messages.most_common(8)
    fig, ax = plt.subplots(figsize=(8, 0.4 * max(1, len(common)) + 1))
    ax.barh([m[:50] for m, _ in common][::-1], [c for _, c in common][::-1], color="0.3")
    ax.set_xlabel("failed cases")
    figures.append(("Most common failure messages", _save(fig, out / "messages.png"),
                    "A bar chart of the most frequent messages of failed hidden cases."))

    kinds = [k.value for k in Kind]
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.bar(kinds, [s.kinds.get(k, 0) for k in kinds], color="#a40e26")
    ax.set_ylabel("recorded reasons")
    ax.tick_params(axis="x", rotation=30)
    figures.append(("Timeouts and sandbox violations", _save(fig, out / "incidents.png"),
                    "A bar chart counting recorded reasons by kind: timeouts, dead kernels, resource limits, banned names, tampering and unreadable files."))

    e = html.escape
    rows = "".join(f"<tr><td>{e(m)}</td><td>{c}</td></tr>" for m, c in common)
    page = ["<!doctype html><html lang='en'><head><meta charset='utf-8'>",
            f"<title>{e(assignment)}: grading report</title></head><body>",
            f"<h1>{e(assignment)}: grading report ({len(names)} submissions)</h1>"]
    for title, png, alt in figures:
        page.append(f"<h2>{e(title)}</h2><img src='{png}' alt='{e(alt)}'>")
    page.append(f"<h2>Failure messages</h2><table><tr><th>message</th><th>count</th></tr>{rows}</table>")
    page.append("<h2>Incidents by kind</h2><ul>" + "".join(
        f"<li>{e(k)}: {s.kinds.get(k, 0)}</li>" for k in kinds) + "</ul></body></html>\n")
    index = out / "index.html"
    index.write_text("\n".join(page))
    return index


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    print(f"report: {write(course, args.assignment, args.db)}")


def add_parser(sub):
    p = sub.add_parser("report", help="write an HTML grading report with plots", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("assignment")
    p.add_argument("--db", help="gradebook URL (default: the course's sqlite gradebook.db)")
    p.set_defaults(run=run)
    return p
