"""The thin command line: one module per command, each adding its own sub-parser."""
from __future__ import annotations

import argparse
import os
import warnings
import sys
from pathlib import Path

from autograder.authoring import build, release
from autograder.grading import grade
from autograder.qa import sample_class
from autograder.reporting import export, feedback, report

COMMANDS = [build, release, grade, feedback, export, report, sample_class]


def main(argv=None) -> int:
    # nbgrader 0.9's Gradebook trips SQLAlchemy 2.1's autoflush warning on every
    # submission; it is harmless and would bury the grade table.
    from sqlalchemy.exc import SAWarning

    warnings.filterwarnings("ignore", category=SAWarning)
    # nbgrader's Gradebook runs the `alembic` executable: keep our venv's bin/ on PATH
    # even when the venv is not activated.
    bindir = str(Path(sys.executable).parent)
    if bindir not in os.environ.get("PATH", "").split(os.pathsep):
        os.environ["PATH"] = bindir + os.pathsep + os.environ.get("PATH", "")
    parser = argparse.ArgumentParser(prog="python -m autograder", description=__doc__)
    parser.add_argument("--course", help="course directory (default: ./course in the repository)")
    sub = parser.add_subparsers(dest="command", required=True)
    for command in COMMANDS:
        # --course is accepted after the command name too.
        command.add_parser(sub).add_argument("--course", default=argparse.SUPPRESS,
                                             help="course directory")
    args = parser.parse_args(argv)
    args.run(args)
    return 0
