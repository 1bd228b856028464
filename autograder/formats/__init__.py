"""The on-disk formats between the stages, each owned by one module.

``hidden``: the manifest, the hidden inputs and the expected values (written by
``build``; read by grading). ``answers``: what the in-kernel collection step
writes and how the trusted side reads it. ``record``: the grading record of one
submission (written once per grading run; read by the table, feedback and the
report).
"""
