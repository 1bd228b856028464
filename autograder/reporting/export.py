"""``export``: nbgrader's grade CSV, written by its own CsvExportPlugin."""
from __future__ import annotations

import argparse
from pathlib import Path

from nbgrader.api import Gradebook
from nbgrader.plugins.export import CsvExportPlugin

from autograder.paths import Course


def export_csv(course: Course, destination: Path, db_url: str | None = None) -> Path:
    plugin = CsvExportPlugin()
    plugin.to = str(destination)
    with Gradebook(db_url or course.db_url) as gb:
        plugin.export(gb)
    return destination


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    path = export_csv(course, Path(args.to) if args.to else course.root / "grades.csv", args.db)
    print(f"wrote {path}")


# The command reads or writes the gradebook: the CLI gives it --db.
USES_GRADEBOOK = True


def add_parser(sub):
    p = sub.add_parser("export", help="write nbgrader's grade CSV", description=__doc__)
    p.add_argument("--to", help="CSV file to write (default: COURSE/grades.csv)")
    p.set_defaults(run=run)
    return p
