"""Code that runs inside the student's kernel or at the student's home.

Nothing here is imported by the grader: ``guard.py`` and ``collect.py`` are
sent to the kernel as source, and ``cvc_checks.py`` is released next to the
notebooks. Each imports only the standard library and numpy, never this
project (a test checks it), because the student's environment has neither
``autograder`` nor ``solutions``.
"""
