"""Plain text to HTML for the atlas and catalogue pages.

The texts use two marks only: words in backticks are code, and words in
single asterisks (``*like this*``, no space inside the marks) are
emphasised.  Docstrings of the scene modules also use reStructuredText roles
(``:mod:`x```) and double backticks; those become code as well, so no raw
markup reaches the page.
"""

from __future__ import annotations

import html
import re

__all__ = ["inline", "paragraphs"]

# :role:`text`, ``text`` or `text`.
_CODE = re.compile(r"(?::[a-z]+:)?``(?P<a>[^`]+)``|(?::[a-z]+:)?`(?P<b>[^`]+)`")


# *word* or *a few words*: no space just inside the asterisks, none of them doubled.
_EMPHASIS = re.compile(r"(?<![\w*])\*(?=[^\s*])([^*]*?[^\s*])\*(?![\w*])")


def _prose(text: str) -> str:
    return _EMPHASIS.sub(r"<em>\1</em>", html.escape(text))


def inline(text: str) -> str:
    """Escape ``text`` for HTML; backticked words become ``<code>``, ``*words*`` ``<em>``."""
    out, pos = [], 0
    for m in _CODE.finditer(text):
        out.append(_prose(text[pos:m.start()]))
        word = m.group("a") or m.group("b")
        out.append(f"<code>{html.escape(word.lstrip('~'))}</code>")
        pos = m.end()
    out.append(_prose(text[pos:]))
    return "".join(out)


def paragraphs(text: str) -> str:
    """Blank-line separated paragraphs as ``<p>``; lines starting with ``* `` or
    ``- `` as a list."""
    blocks = [b.strip() for b in re.split(r"\n\s*\n", text.strip()) if b.strip()]
    parts = []
    for b in blocks:
        lines = b.splitlines()
        if all(re.match(r"\s*[*-] ", ln) or ln.startswith("  ") for ln in lines) and \
                re.match(r"\s*[*-] ", lines[0]):
            items, cur = [], []
            for ln in lines:
                if re.match(r"\s*[*-] ", ln):
                    if cur:
                        items.append(" ".join(cur))
                    cur = [re.sub(r"^\s*[*-] ", "", ln)]
                else:
                    cur.append(ln.strip())
            items.append(" ".join(cur))
            parts.append("<ul>" + "".join(f"<li>{inline(i)}</li>" for i in items) + "</ul>")
        else:
            parts.append(f"<p>{inline(' '.join(ln.strip() for ln in lines))}</p>")
    return "".join(parts)
