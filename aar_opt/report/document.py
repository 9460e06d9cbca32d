"""Markdown building blocks and the HTML rendering of a Markdown report."""

from __future__ import annotations

import html
import math
from collections.abc import Sequence

CSS = (
    "body{font-family:system-ui,sans-serif;max-width:72rem;margin:2rem auto;padding:0 1rem}"
    "table{border-collapse:collapse;font-size:0.85rem}"
    "th,td{border:1px solid #ccc;padding:0.2rem 0.5rem;text-align:right}"
    "th:first-child,td:first-child{text-align:left}img{max-width:100%}"
    "code{background:#f4f4f4}"
)


def number(value: float | None, digits: int = 4) -> str:
    """A number for a table cell: ``digits`` significant figures, ``-`` when missing."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if isinstance(value, float) and math.isinf(value):
        return "inf" if value > 0 else "-inf"
    if value == 0:
        return "0"
    if abs(value) >= 10 ** digits:
        return f"{value:.0f}"
    return f"{value:.{digits}g}"


def _cell(value: object) -> str:
    return str(value).replace("|", "\\|").replace("\n", " ")


def table(headers: Sequence[str], rows: Sequence[Sequence[object]], left: int = 1) -> str:
    """A Markdown (GitHub) table; the first ``left`` columns left-aligned, the others right."""
    lines = ["| " + " | ".join(_cell(h) for h in headers) + " |",
             "|" + "|".join([":---"] * left + ["---:"] * (len(headers) - left)) + "|"]
    lines += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def to_html(markdown: str, title: str) -> str:
    """A standalone HTML page rendering ``markdown`` (tables included)."""
    from markdown_it import MarkdownIt

    body = MarkdownIt("commonmark").enable("table").render(markdown)
    return (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{html.escape(title)}"
            f"</title><style>{CSS}</style></head><body>\n{body}</body></html>\n")
