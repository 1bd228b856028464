"""Build, release and grade the CV Companion exercises on top of nbgrader.

The sub-packages follow the data, in order:

``authoring``
    exercises/ + solutions/ -> nbgrader source notebooks and hidden cases (``build``),
    then the student release (``release``).
``formats``
    every file the stages hand to each other: the hidden folder (manifest,
    inputs, expected values), the answers folder, the grading record.
``in_kernel``
    code that runs *inside* the student's kernel (the guard, the collection
    step) or at the student's home (the visible-check helper). It is sent as
    source or released as a file and imports nothing of this project.
``grading``
    the trusted side: staging, sanitising against the release, the sandbox,
    the kernel, scoring, the banned-names check, late penalties and the
    gradebook (``grade``).
``reporting``
    what the instructor and students read afterwards: feedback, the report,
    the grade export.
``qa``
    tools that check the product itself: mutants, the sample class, the scan
    for reference code and hidden data.
"""
