"""The study report of `telos study` (tools/study_report.py): loading a study database,
statistics, the claims, the robustness table, the figures and the report's text."""
