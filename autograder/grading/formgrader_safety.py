"""Nothing a student wrote may run in the grader's browser.

Formgrader shows the *autograded* notebook
(``autograded/<student>/<assignment>/<notebook>.ipynb``) through nbconvert's
``HTMLExporter`` with nbgrader's ``formgrade`` template. That template's
``markdowncell`` block renders ``cell.source | markdown2html |
strip_files_prefix`` with no ``clean_html``, whatever
``HTMLExporter.sanitize_html`` says, and mistune passes raw HTML and
``javascript:`` links through: a written answer holding ``<script>`` runs in
the instructor's session. So the notebook itself is made inert before nbgrader
writes it (``NeutraliseActiveContent`` is ``INERT_STAGES``, the last stage of each
grading worker); that holds for our ``grade``, for formgrader's own "autograde"
button (which runs ``grade``) and for any renderer of the autograded file, not
only for one template.

- A markdown cell is rendered exactly as formgrader renders it and the result
  is checked with a whitelist sanitiser (nbconvert's own, ``turbohtml``). A
  cell with nothing to remove is left as it is, so honest markdown, math and
  pasted images are untouched. Otherwise the cell's source becomes the
  sanitised HTML (disallowed tags shown as text, so the grader sees what was
  tried); if even that does not render clean, the source is shown as a code
  block. The submitted file keeps the original.
- Code cell outputs keep only plain text and PNG/JPEG images: HTML, SVG,
  JavaScript, Markdown, LaTeX and widget outputs are removed.
- Attachments keep PNG, JPEG and GIF images within a size cap
  (:func:`safe_attachments`, also used when a submission is rebuilt).
"""
from __future__ import annotations

import functools
import re
import urllib.parse

from nbconvert.exporters import HTMLExporter
from nbconvert.filters import strip_files_prefix
from nbgrader.preprocessors import NbGraderPreprocessor
from traitlets import Integer
from turbohtml.clean import OnDisallowed, Policy, sanitize_report

from autograder.formats.cells import grade_id
from autograder.formats.record import Kind, NotebookRecord
from autograder.paths import Course

IMAGE_TYPES = ("image/png", "image/jpeg", "image/gif")
# What the classic/formgrade templates render inertly: text is escaped, images are <img src=data:...>.
OUTPUT_TYPES = ("text/plain", "image/png", "image/jpeg")
MAX_ATTACHMENT_BYTES = 2 * 1024 * 1024
MAX_ATTACHMENTS = 20

_BASE64 = re.compile(r"[A-Za-z0-9+/=\s]*\Z")
_DATA_IMAGE = re.compile(r"data:image/(png|jpeg|gif);base64,[A-Za-z0-9+/=\s]*\Z", re.IGNORECASE)

# Everything nbconvert's markdown renderer emits for honest markdown, and no more.
_TAGS = frozenset(
    "p h1 h2 h3 h4 h5 h6 a strong em b i u s del ins sub sup small mark kbd code pre span div "
    "blockquote ul ol li dl dt dd hr br img table thead tbody tfoot tr th td caption".split())
_ATTRIBUTES = {
    "*": frozenset({"class"}),
    "a": frozenset({"href", "title", "class"}),
    "img": frozenset({"src", "alt", "title", "width", "height"}),
    "ol": frozenset({"start"}),
    "th": frozenset({"style", "align", "colspan", "rowspan"}),
    "td": frozenset({"style", "align", "colspan", "rowspan"}),
    **{f"h{n}": frozenset({"id", "class"}) for n in range(1, 7)},
}


def _policy(dropped: list) -> Policy:
    """The whitelist; ``dropped`` collects what the attribute filter refuses (turbohtml does not report those)."""
    def only_data_images(tag, attribute, value):
        # An image is shown only from data the notebook carries: no request leaves the
        # instructor's browser for a student's URL, and no data: URL but a raster image.
        url = value.strip()
        if tag == "img" and attribute == "src" and not _DATA_IMAGE.match(url):
            dropped.append(f"{tag} {attribute}")
            return None
        if url.lower().startswith("data:") and attribute != "src":
            dropped.append(f"{tag} {attribute}")
            return None
        return value

    return Policy(tags=_TAGS, attributes=_ATTRIBUTES, url_schemes=frozenset({"http", "https", "mailto", "data"}),
                  allow_relative_urls=False, allow_fragment_urls=True, on_disallowed_tag=OnDisallowed.ESCAPE,
                  attribute_filter=only_data_images)


def active_markup(html: str) -> tuple[str, list[str]]:
    """(the sanitised html, what the whitelist removed from ``html``: empty when it is inert)."""
    dropped: list[str] = []
    clean, removed = sanitize_report(html, _policy(dropped))
    found = [r.tag if r.attribute is None else f"{r.tag} {r.attribute}" for r in removed] + dropped
    return clean, list(dict.fromkeys(found))


@functools.cache
def _exporter() -> HTMLExporter:
    return HTMLExporter()


def render_markdown(cell) -> str:
    """The cell's HTML exactly as formgrader's template makes it (``markdown2html | strip_files_prefix``)."""
    return strip_files_prefix(_exporter().markdown2html({"cell": cell, "resources": {}}, cell.source))


def _attachment_refs(source: str) -> set[str]:
    return set(re.findall(r"attachment:([^\s)\"'<>\]]+)", source))


def _drop_missing_attachment_refs(cell) -> bool:
    """Point references to attachments the cell lacks at an inert fragment: nbconvert raises on them."""
    have = set(cell.get("attachments", {}))
    missing = {ref for ref in _attachment_refs(cell.source)
               if ref not in have and urllib.parse.unquote(ref) not in have}
    for ref in sorted(missing, key=len, reverse=True):
        cell.source = cell.source.replace(f"attachment:{ref}", "#attachment-removed")
    return bool(missing)


def _as_code_block(source: str) -> str:
    fence = "`" * max(3, max((len(m) for m in re.findall(r"`+", source)), default=0) + 1)
    return f"{fence}text\n{source}\n{fence}\n"


def _rendered_clean(cell) -> tuple[bool, str, list[str]]:
    try:
        html = render_markdown(cell)
    except Exception as exc:  # nbconvert raises InvalidNotebook and others on a malformed cell
        return False, "", [f"render failed ({type(exc).__name__})"]
    clean, found = active_markup(html)
    return not found, clean, found


def neutralise_markdown(cell) -> list[str]:
    """Make one markdown cell render inertly; return what was found (empty: the cell was left as it was)."""
    found = []
    if _drop_missing_attachment_refs(cell):
        found.append("a reference to a missing attachment")
    ok, clean, active = _rendered_clean(cell)
    if ok:
        return found
    found += active
    # One HTML block on one line: mistune passes it through verbatim (a blank line would end it).
    cell.source = '<div class="cvc-sanitised">' + clean.replace("\r", "").replace("\n", "&#10;") + "</div>"
    ok, _, _ = _rendered_clean(cell)
    if not ok:
        cell.source = _as_code_block(cell.source)
        cell.pop("attachments", None)
    return found


def neutralise_outputs(cell) -> list[str]:
    """Keep only inert output types of a code cell; return the MIME types removed."""
    removed = []
    for out in cell.get("outputs", []):
        if out.get("output_type") not in ("display_data", "execute_result"):
            continue
        data = out.get("data", {})
        for mime in list(data):
            keep = mime in OUTPUT_TYPES and isinstance(data[mime], str)
            if keep and mime.startswith("image/"):
                keep = bool(_BASE64.match(data[mime]))
            if not keep:
                removed.append(mime)
                del data[mime]
        if not data:
            data["text/plain"] = "[output removed by the grader: only text and PNG/JPEG images are shown]"
        # Output metadata steers the templates (file names, sizes, "unconfined"): not the student's to set.
        out["metadata"] = {}
    return list(dict.fromkeys(removed))


def safe_attachments(attachments, max_bytes: int = MAX_ATTACHMENT_BYTES,
                     max_count: int = MAX_ATTACHMENTS) -> tuple[dict, list[str]]:
    """(the attachments worth keeping, a reason for each one dropped): PNG/JPEG/GIF within ``max_bytes``."""
    kept, reasons = {}, []
    if not isinstance(attachments, dict):
        return kept, (["the cell's attachments were not a mapping: dropped"] if attachments else [])
    for name, bundle in attachments.items():
        if len(kept) >= max_count:
            reasons.append(f"attachment {name!s:.80} was dropped: more than {max_count} attachments in one cell")
            continue
        if not isinstance(bundle, dict):
            reasons.append(f"attachment {name!s:.80} was dropped: it is not a MIME bundle")
            continue
        images = {}
        for mime, value in bundle.items():
            if mime not in IMAGE_TYPES:
                reasons.append(f"attachment {name!s:.80} ({mime!s:.40}) was dropped: only PNG, JPEG and GIF images are kept")
                continue
            value = "".join(value) if isinstance(value, list) else value
            if not isinstance(value, str) or len(value) * 3 // 4 > max_bytes:
                reasons.append(f"attachment {name!s:.80} ({mime}) was dropped: larger than {max_bytes} bytes")
                continue
            if not _BASE64.match(value):  # it goes into <img src="data:...">: a quote would end it
                reasons.append(f"attachment {name!s:.80} ({mime}) was dropped: not base64 data")
                continue
            images[mime] = value
        if images:
            kept[name] = images
    return kept, reasons


class NeutraliseActiveContent(NbGraderPreprocessor):
    """Strip active HTML from markdown, outputs and attachments before the autograded notebook is written."""

    max_attachment_bytes = Integer(MAX_ATTACHMENT_BYTES, help="Largest attachment image kept, in bytes.").tag(config=True)

    def preprocess(self, nb, resources):
        reasons = []
        for index, cell in enumerate(nb.cells):
            where = grade_id(cell) or f"#{index + 1}"
            if "attachments" in cell:
                kept, dropped = safe_attachments(cell.attachments, self.max_attachment_bytes)
                reasons += [f"cell {where}: {r}" for r in dropped]
                if kept:
                    cell.attachments = kept
                else:
                    del cell["attachments"]
            if cell.cell_type == "markdown":
                found = neutralise_markdown(cell)
                if found:
                    reasons.append(f"cell {where}: active HTML ({', '.join(found[:6])}) was removed "
                                   "from what formgrader shows")
            elif cell.cell_type == "code":
                removed = neutralise_outputs(cell)
                if removed:
                    reasons.append(f"cell {where}: {', '.join(removed[:6])} output was removed "
                                   "from what formgrader shows")
            elif cell.cell_type == "raw":
                # A raw cell marked text/html is pasted into nbconvert's HTML as it is.
                cell.metadata.pop("raw_mimetype", None)
                cell.metadata.pop("format", None)
        record = resources.setdefault("cvc_record", NotebookRecord())
        for reason in reasons:
            record.add(Kind.ACTIVE_CONTENT, reason)
        return nb, resources


def formgrader_html(course: Course, student: str, assignment: str, notebook: str) -> str:
    """The page nbgrader 0.9.6's formgrader serves for one submission, made in-process.

    As ``FormgradeExtension`` and ``SubmissionHandler`` do: the course's
    ``nbgrader_config.py`` plus the extension's own extra config (the
    ``formgrade`` template), then ``HTMLExporter.from_filename`` on the
    autograded notebook.
    """
    from nbgrader.server_extensions.formgrader.formgrader import FormgradeExtension
    from traitlets.config.loader import PyFileConfigLoader

    config = PyFileConfigLoader(str(course.config_file)).load_config()
    config.merge(FormgradeExtension(config=config).build_extra_config())
    path = course.autograded(student, assignment) / f"{notebook}.ipynb"
    resources = {"assignment_id": assignment, "notebook_id": notebook, "submission_id": "0", "index": 0,
                 "total": 1, "base_url": "", "student": student, "last_name": None, "first_name": None,
                 "notebook_path": f"autograded/{student}/{assignment}/{notebook}.ipynb"}
    html, _ = HTMLExporter(config=config).from_filename(str(path), resources=resources)
    return html
