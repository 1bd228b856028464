"""Build, release and grade the CV Companion exercises on top of nbgrader."""
