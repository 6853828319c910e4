"""A self-contained HTML report: sections of escaped text, tables and embedded PNG figures.

The report is one file with no external references: figures are embedded as base64 ``data:``
URIs, the style sheet is inline. Only this module writes HTML; callers assemble
:class:`Section` values from the helpers (:func:`html_table`, :func:`html_image`,
:func:`html_pre`, :func:`html_paragraph`), which escape every piece of text they are given.
"""

from __future__ import annotations

import base64
import html
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tango_planner.errors import InputError
from tango_planner.io.atomic import write_text

__all__ = ["Section", "append_sections", "html_image", "html_link", "html_markdown",
           "html_paragraph", "html_pre", "html_table", "write_html_report"]

_STYLE = """
body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; margin: 2em auto;
       max-width: 1100px; color: #222; line-height: 1.45; padding: 0 1em; }
h1 { border-bottom: 2px solid #345; padding-bottom: .2em; }
h2 { margin-top: 2em; border-bottom: 1px solid #ccc; padding-bottom: .15em; color: #234; }
table { border-collapse: collapse; margin: .8em 0; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: .3em .6em; text-align: left; vertical-align: top;
         overflow-wrap: anywhere; }
th { background: #eef2f6; }
tr:nth-child(even) td { background: #fafbfc; }
pre { background: #f4f4f4; padding: .8em; overflow-x: auto; font-size: 0.85em; }
figure { margin: 1em 0; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #555; margin-top: .3em; }
.meta { color: #555; font-size: 0.92em; }
table.kv td:first-child { background: #eef2f6; font-weight: 600; }
"""


@dataclass(frozen=True)
class Section:
    """One ``<h2>`` section of the report.

    Attributes
    ----------
    title : str
        Plain text (escaped when written).
    body : str
        HTML fragment, made from this module's helpers (already escaped).
    anchor : str
        ``id`` of the heading (letters, digits, ``-``); empty for none.
    """

    title: str
    body: str
    anchor: str = ""


def _plain(v: Any) -> str:
    """Readable text for a value: no Python ``{...}``/``[...]`` reprs in a report."""
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, dict):
        return "; ".join(f"{k}: {_plain(x)}" for k, x in v.items()) or "none"
    if isinstance(v, (list, tuple)):
        return ", ".join(_plain(x) for x in v) or "none"
    if v is None:
        return "n/a"
    return str(v)


def _cell(v: Any) -> str:
    return html.escape(_plain(v))


def html_table(headers: Sequence[str], rows: Sequence[Sequence[Any]]) -> str:
    """An HTML table; floats are shown with 4 significant digits, everything is escaped.

    Dicts, lists and tuples in cells are written as readable text (``key: value; ...``,
    ``a, b``), never as Python reprs. Headers that are all empty give a key/value table with no
    header row.

    Parameters
    ----------
    headers : sequence of str
    rows : sequence of sequences
        Every row has ``len(headers)`` cells.

    Returns
    -------
    str

    Raises
    ------
    InputError
        A row has the wrong number of cells.
    """
    for i, r in enumerate(rows):
        if len(r) != len(headers):
            raise InputError(f"table row {i} has {len(r)} cells, expected {len(headers)} "
                             f"(one per header)")
    body = "".join("<tr>" + "".join(f"<td>{_cell(c)}</td>" for c in r) + "</tr>" for r in rows)
    if not any(h.strip() for h in headers):
        # a key/value table: no header row at all (rather than a row of empty headers)
        return f'<table class="kv"><tbody>{body}</tbody></table>'
    head = "".join(f"<th>{html.escape(h)}</th>" for h in headers)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def html_image(path: str | os.PathLike[str], caption: str = "", alt: str = "") -> str:
    """A ``<figure>`` with a PNG embedded as a base64 data URI.

    Parameters
    ----------
    path : path-like
        An existing PNG file.
    caption : str
        Plain-text caption.
    alt : str
        Alternative text (default: the caption).

    Returns
    -------
    str

    Raises
    ------
    InputError
        The file does not exist or is not a PNG.
    """
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise InputError(f"figure {p} cannot be read: {exc.strerror}; expected an existing PNG"
                         ) from None
    if not data.startswith(b"\x89PNG\r\n\x1a\n"):
        raise InputError(f"figure {p} is not a PNG file")
    b64 = base64.b64encode(data).decode("ascii")
    cap = f"<figcaption>{html.escape(caption)}</figcaption>" if caption else ""
    return (f'<figure><img src="data:image/png;base64,{b64}" '
            f'alt="{html.escape(alt or caption, quote=True)}">{cap}</figure>')


def html_pre(text: str) -> str:
    """Preformatted, escaped text (e.g. a Markdown table printed by the CLI)."""
    return f"<pre>{html.escape(text)}</pre>"


def html_markdown(text: str) -> str:
    """Text with Markdown pipe tables (e.g. ``tango info``'s summary) as HTML tables whose cells
    wrap (a ``<pre>`` of a wide table scrolls sideways); other lines become paragraphs.

    Parameters
    ----------
    text : str
        Lines; a run of lines starting with ``|`` is one table, its first row the header (all
        empty: a key/value table) and ``|---|`` rows skipped.

    Returns
    -------
    str
        HTML fragment (escaped).
    """
    out: list[str] = []
    rows: list[list[str]] = []

    def flush() -> None:
        if rows:
            head, body = rows[0], rows[1:]
            width = len(head)
            body = [(r + [""] * width)[:width] for r in body]
            out.append(html_table(head, body) if body else html_table([""] * width, [head]))
            rows.clear()

    for line in text.splitlines():
        t = line.strip()
        if t.startswith("|"):
            cells = [c.strip() for c in t.strip("|").split("|")]
            if not all(set(c) <= set("-: ") for c in cells):
                rows.append(cells)
            continue
        flush()
        if t:
            out.append(html_paragraph(t))
    flush()
    return "".join(out)


def html_paragraph(text: str, *, css_class: str = "") -> str:
    """An escaped paragraph, optionally with a CSS class (``meta`` for small grey text)."""
    cls = f' class="{html.escape(css_class, quote=True)}"' if css_class else ""
    return f"<p{cls}>{html.escape(text)}</p>"


def html_link(href: str, text: str) -> str:
    """A paragraph with one link (``href`` relative to the report, e.g. a Meshcat page)."""
    return (f'<p><a href="{html.escape(href, quote=True)}">{html.escape(text)}</a></p>')


def _section_html(s: Section) -> str:
    anchor = f' id="{html.escape(s.anchor, quote=True)}"' if s.anchor else ""
    return f"<h2{anchor}>{html.escape(s.title)}</h2>\n{s.body}"


def _toc_item(s: Section) -> str:
    return (f'<li><a href="#{html.escape(s.anchor, quote=True)}">{html.escape(s.title)}</a>'
            "</li>")


def _write_atomic(p: Path, text: str, what: str = "the report") -> None:
    """Write ``text`` (UTF-8) to ``p`` atomically, mode 0644 (a report is meant to be shared).

    Raises
    ------
    InputError
        The file cannot be written (the message names ``what``).
    """
    try:
        write_text(p, text)
    except OSError as exc:
        raise InputError(f"cannot write {what} to {p}: {exc.strerror}") from None


def append_sections(path: str | os.PathLike[str], sections: Sequence[Section], *,
                    first: bool = False) -> str:
    """Append sections (and their table-of-contents entries) to a report written here.

    Parameters
    ----------
    path : path-like
        A report written by :func:`write_html_report`.
    sections : sequence of Section
    first : bool
        Put them before the report's first section (and first in its contents) instead.

    Returns
    -------
    str
        ``path``.

    Raises
    ------
    InputError
        The file cannot be read or written, or was not written by :func:`write_html_report`.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError(f"cannot read the report {p}: {exc.strerror}") from None
    end = "</body></html>"
    if end not in text:
        raise InputError(f"{p} is not a report written by write_html_report")
    toc = "".join(_toc_item(s) for s in sections if s.anchor)
    body = "\n".join(_section_html(s) for s in sections)
    if first and "<h2" in text:
        if toc and "<nav><ul>" in text:
            text = text.replace("<nav><ul>", "<nav><ul>" + toc, 1)
        i = text.index("<h2")
        text = text[:i] + body + "\n" + text[i:]
    else:
        if toc and "</ul></nav>" in text:
            text = text.replace("</ul></nav>", toc + "</ul></nav>", 1)
        text = text.replace(end, body + "\n" + end, 1)
    _write_atomic(p, text)
    return os.fspath(p)


def write_html_report(path: str | os.PathLike[str], title: str, sections: Sequence[Section],
                      *, preamble: str = "") -> str:
    """Write a self-contained HTML report atomically (temp file in the same folder + rename).

    Parameters
    ----------
    path : path-like
        Output file; its folder must exist.
    title : str
        Page title and ``<h1>`` (plain text).
    sections : sequence of Section
    preamble : str
        HTML fragment between the title and the table of contents.

    Returns
    -------
    str
        ``path``.

    Raises
    ------
    InputError
        The folder does not exist or cannot be written.
    """
    p = Path(path)
    if not p.parent.is_dir():
        raise InputError(f"report folder {p.parent} does not exist; create it first")
    toc = "".join(_toc_item(s) for s in sections if s.anchor)
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{html.escape(title)}</title><style>{_STYLE}</style></head><body>",
        f"<h1>{html.escape(title)}</h1>",
        preamble,
        f"<nav><ul>{toc}</ul></nav>" if toc else "",
    ]
    parts += [_section_html(s) for s in sections]
    parts.append("</body></html>\n")
    _write_atomic(p, "\n".join(parts))
    return os.fspath(p)
