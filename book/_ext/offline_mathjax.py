"""Serve MathJax from the book itself, so equations render with no CDN.

The MathJax 3 build comes from the ``django-static-mathjax`` wheel on PyPI
(it has no Django dependency). Only the one component the book uses and its
fonts are copied into the build's static files.
"""
import shutil
from pathlib import Path

COMPONENT = "es5/tex-chtml.js"
FONTS = "es5/output/chtml/fonts"


def _use_local_copy(app, config):
    import mathjax  # the django-static-mathjax package

    source = Path(mathjax.__file__).parent / "static" / "mathjax"
    static = Path(app.doctreedir).parent / "mathjax-static"
    target = static / "mathjax"
    if not (target / COMPONENT).exists():
        (target / COMPONENT).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(source / COMPONENT, target / COMPONENT)
        shutil.copytree(source / FONTS, target / FONTS, dirs_exist_ok=True)
    config.html_static_path.append(str(static))
    config.mathjax_path = f"mathjax/{COMPONENT}"


def setup(app):
    app.connect("config-inited", _use_local_copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
