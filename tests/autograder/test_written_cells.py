"""``build`` refuses a written-answer cell that swallowed a heading or a question.

nbgrader replaces a written cell's text in the release, so anything that slipped
into it (a missing ``+++`` before the next part) would vanish for students.
"""
import pytest

from autograder.authoring.exercise import ExerciseError, build_notebook

HEADER = """---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
kernelspec:
  name: python3
  display_name: Python 3
---

# A tiny exercise (2 points)

Why is the sky blue?

+++ {"tags": ["written"], "cvc": {"grade_id": "sky-answer", "points": 2}}

**Model answer.** Rayleigh scattering grows as the inverse fourth power of the wavelength.

**Rubric (2 points).** 2: scattering, shorter wavelengths scattered more.
"""


def write(tmp_path, tail):
    path = tmp_path / "tiny.md"
    path.write_text(HEADER + tail)
    return path


def test_a_clean_written_cell_builds(tmp_path):
    built = build_notebook(write(tmp_path, "\n+++\n\n## Part B\n\nMore text.\n"), "tiny")
    assert any(c.metadata.get("nbgrader", {}).get("grade_id") == "sky-answer" for c in built.notebook.cells)
    assert any(c.source.startswith("## Part B") for c in built.notebook.cells)


def test_a_heading_inside_a_written_cell_is_refused(tmp_path):
    path = write(tmp_path, "\n## Part B: the next question (1 point)\n\nCompute something.\n")
    with pytest.raises(ExerciseError, match=r"tiny\.md: written cell 'sky-answer' holds a heading"):
        build_notebook(path, "tiny")


def test_a_question_inside_a_written_cell_is_refused(tmp_path):
    path = write(tmp_path, "\nAnd what colour is the sunset, and why?\n")
    with pytest.raises(ExerciseError, match=r"tiny\.md: written cell 'sky-answer' holds a question"):
        build_notebook(path, "tiny")


def test_a_heading_in_a_code_fence_of_the_model_answer_is_allowed(tmp_path):
    path = write(tmp_path, "\n```python\n# a comment, not a heading\nx = 1\n```\n")
    build_notebook(path, "tiny")


def test_a_mistyped_tag_is_refused(tmp_path):
    from autograder.authoring.exercise import ExerciseError, build_notebook

    md = tmp_path / "typo.md"
    md.write_text(HEADER + "```{code-cell} ipython3\n---\ntags: [solutoin]\ncvc: {grade_id: x}\n---\nx = 1\n```\n")
    with pytest.raises(ExerciseError, match="solutoin"):
        build_notebook(md, "a1")


def test_a_written_cell_without_points_names_the_cell(tmp_path):
    from autograder.authoring.exercise import ExerciseError, build_notebook

    md = tmp_path / "nopoints.md"
    md.write_text(HEADER + '+++ {"tags": ["written"], "cvc": {"grade_id": "why"}}\n\n**Model answer.** Because.\n')
    with pytest.raises(ExerciseError, match="'why' needs cvc.points"):
        build_notebook(md, "a1")
