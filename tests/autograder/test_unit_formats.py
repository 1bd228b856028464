"""``formats.record`` and ``formats.hidden``: the files the stages hand each other, round-tripped in ``tmp_path``."""
from __future__ import annotations

import json

import numpy as np
import pytest

from autograder.formats import hidden, record
from autograder.formats.record import CaseResult, GradingRecord, Kind, NotebookRecord, Reason
from autograder.paths import Course


# -- the grading record -------------------------------------------------------------------

@pytest.fixture
def graded():
    rec = GradingRecord("a1", "alice")
    rec.add("nb", Kind.TAMPERED, "test cell check was edited: restored")
    rec.add(record.WHOLE_SUBMISSION, Kind.TIMESTAMP, "timestamp.txt could not be read")
    rec.notebook("nb").tests["check"] = record.TestResult(
        score=1.5, max=3.0, passed=1, total=2, visible_check_passed=True,
        cases=[CaseResult("c00", "small", True, ""), CaseResult("c01", "tie", False, "values differ")],
        visible_output="OK", visible_images=["iVBORw0KGgo="])
    return rec


def test_a_record_survives_json(graded):
    again = GradingRecord.from_json(graded.to_json())
    assert again == graded


def test_kinds_come_back_as_kinds(graded):
    again = GradingRecord.from_json(graded.to_json())
    assert [r.kind for r in again.reasons()] == [Kind.TAMPERED, Kind.TIMESTAMP]
    assert all(type(r.kind) is Kind for r in again.reasons())
    assert again.has(Kind.TIMESTAMP) and not again.has(Kind.BANNED)


def test_every_kind_survives_json():
    rec = GradingRecord("a1", "bob")
    for kind in Kind:
        rec.add("nb", kind, f"about {kind.name}")
    assert [r.kind for r in GradingRecord.from_json(rec.to_json()).reasons()] == list(Kind)


def test_kinds_are_written_as_their_words(graded):
    reasons = json.loads(graded.to_json())["notebooks"]["nb"]["reasons"]
    assert reasons == [{"kind": "tampering", "text": "test cell check was edited: restored"}]


def test_an_unknown_kind_is_refused_on_reading(graded):
    text = graded.to_json().replace('"tampering"', '"made up"')
    with pytest.raises(ValueError, match="'made up' is not a valid Kind"):
        GradingRecord.from_json(text)


def test_add_keeps_one_reason_per_text():
    nb = NotebookRecord()
    nb.add(Kind.TAMPERED, "cells were reordered")
    nb.add(Kind.TAMPERED, "cells were reordered")
    nb.add(Kind.MISSING, "cells were reordered")  # the text decides, not the kind
    nb.add(Kind.TAMPERED, "the kernelspec was changed")
    assert nb.reasons == [Reason(Kind.TAMPERED, "cells were reordered"),
                          Reason(Kind.TAMPERED, "the kernelspec was changed")]


def test_add_takes_a_kind_by_its_value():
    nb = NotebookRecord()
    nb.add("banned name", "uses cv2")
    assert nb.reasons == [Reason(Kind.BANNED, "uses cv2")]


def test_the_same_text_in_two_notebooks_is_kept_twice():
    rec = GradingRecord("a1", "carol")
    rec.add("one", Kind.LIMIT, "output was cut")
    rec.add("two", Kind.LIMIT, "output was cut")
    assert len(rec.reasons()) == 2


def test_reading_a_record_never_written_is_empty(tmp_path):
    rec = record.read(Course.at(tmp_path), "a1", "nobody")
    assert rec == GradingRecord("a1", "nobody")
    assert rec.reasons() == [] and rec.notebooks == {}


def test_write_then_read(tmp_path, graded):
    course = Course.at(tmp_path)
    record.write(course, graded)
    assert record.path_of(course, "a1", "alice") == tmp_path / "grading" / "records" / "a1" / "alice" / "record.json"
    assert record.read(course, "a1", "alice") == graded
    assert [p.name for p in record.path_of(course, "a1", "alice").parent.iterdir()] == ["record.json"]


def test_write_replaces_the_previous_record(tmp_path, graded):
    course = Course.at(tmp_path)
    record.write(course, graded)
    record.write(course, GradingRecord("a1", "alice"))
    assert record.read(course, "a1", "alice").reasons() == []


# -- the hidden folder --------------------------------------------------------------------

@pytest.fixture
def manifest():
    return hidden.Manifest("nb", {
        "eq-check": hidden.TestEntry("eq", 6.0, "call", "equalize", ["numpy.histogram", "cv2"],
                                     [hidden.CaseRef("c00", "small"), hidden.CaseRef("c01", "tie")]),
        "table-check": hidden.TestEntry("table", 4.0, "answers", None, [],
                                        [hidden.CaseRef("levels", "the value of levels")]),
        "eq-again": hidden.TestEntry("eq2", 1.0, "call", "equalize", ["cv2", "skimage"],
                                     [hidden.CaseRef("c00", "big")]),
    })


def test_a_manifest_survives_its_file(tmp_path, manifest):
    hidden.write_manifest(tmp_path / "h", manifest)
    assert hidden.read_manifest(tmp_path / "h") == manifest


def test_a_folder_without_a_manifest_has_no_hidden_cases(tmp_path):
    assert hidden.read_manifest(tmp_path) is None


def test_the_collection_plan_names_functions_and_variables(manifest):
    assert manifest.collection_plan() == [
        {"test": "eq-check", "kind": "call", "cases": ["c00", "c01"], "function": "equalize"},
        {"test": "table-check", "kind": "answers", "cases": ["levels"]},
        {"test": "eq-again", "kind": "call", "cases": ["c00"], "function": "equalize"},
    ]


def test_the_guard_plan_merges_a_functions_bans_once_each(manifest):
    assert manifest.guard_plan() == {"functions": {"equalize": ["numpy.histogram", "cv2", "skimage"]}}


def test_answers_and_unbanned_functions_are_not_guarded():
    plain = hidden.Manifest("nb", {"t": hidden.TestEntry("s", 1.0, "call", "f", [], [hidden.CaseRef("c00", "x")])})
    assert plain.guard_plan() == {"functions": {}}


def test_call_inputs_are_json_and_npy_never_pickle(tmp_path):
    image = np.arange(6, dtype=np.uint8).reshape(2, 3)
    hidden.write_call_inputs(tmp_path, "c00", (image, 3), {"levels": 8, "mask": np.ones(2, bool)})
    meta = json.loads((tmp_path / "c00.json").read_text())
    assert meta == {"args": [{"npy": "c00.a0.npy"}, {"value": 3}],
                    "kwargs": {"levels": {"value": 8}, "mask": {"npy": "c00.k_mask.npy"}}}
    back = np.load(tmp_path / "c00.a0.npy", allow_pickle=False)
    assert back.dtype == np.uint8 and np.array_equal(back, image)


def test_an_input_that_is_not_a_plain_literal_is_refused(tmp_path):
    with pytest.raises(TypeError):
        hidden.write_call_inputs(tmp_path, "c00", (object(),), {})


@pytest.mark.parametrize("value, structure", [
    (np.array([[1, 2], [3, 4]], dtype=np.int16), "single"),
    ((np.array([1.5]), 3), "tuple"),
])
def test_an_expected_value_survives_its_folder(tmp_path, value, structure):
    hidden.write_expected(tmp_path / "e", value, exact_dtype=True, rtol=1e-3, atol=0.5)
    back = hidden.read_expected(tmp_path / "e")
    assert (back.structure, back.exact_dtype, back.rtol, back.atol) == (structure, True, 1e-3, 0.5)
    _, parts = hidden.to_parts(value)
    assert len(back.parts) == len(parts)
    for got, want in zip(back.parts, parts):
        assert got.dtype == want.dtype and np.array_equal(got, want)


def test_expected_defaults(tmp_path):
    hidden.write_expected(tmp_path / "e", 7)
    back = hidden.read_expected(tmp_path / "e")
    assert (back.structure, back.exact_dtype, back.rtol, back.atol) == ("single", False, 1e-7, 1e-9)
    assert back.parts[0].shape == () and back.parts[0] == 7


def test_the_layout_of_a_hidden_folder(tmp_path):
    assert hidden.expected_folder(tmp_path, "t", "c00") == tmp_path / "expected" / "t" / "c00"
    assert hidden.inputs_folder(tmp_path) == tmp_path / "inputs"
