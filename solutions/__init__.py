"""Reference solutions for CV Companion: the one home of every solution's code.

Conventions used throughout (see the book's "Conventions" page):

* arrays are indexed ``(row, col)``; ``x`` is the column, ``y`` the row, the
  origin is the top-left pixel;
* "round to the nearest integer" means *half up*, ``floor(x + 0.5)``;
* no OpenCV or scikit-image here: those libraries are the oracles in the tests.
"""
