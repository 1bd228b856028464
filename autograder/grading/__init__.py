"""Grading, the trusted side: stage, sanitise, run sandboxed, score, save to the gradebook."""
