"""Reporting: feedback for students, the report for instructors, the grade export."""
