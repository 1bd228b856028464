"""Authoring: MyST exercises and the reference -> nbgrader source, hidden cases and release."""
