"""Learning curves from the event log: executions, summaries, and the terminal, JSON and HTML views.

    from fbcli.report import build, render_text, render_html
    doc = build(db, users=["ana"], task="store")     # the JSON document (docs/interfaces.md)
"""
from fbcli.report.document import build, document
from fbcli.report.executions import Execution, executions
from fbcli.report.html import render_html
from fbcli.report.text import render as render_text

__all__ = ["build", "document", "Execution", "executions", "render_text", "render_html"]
