"""The atlas page: one index.html (plain HTML and CSS, a few lines of script to copy code).

Kept deliberately simple: one column of cards, at most 60em wide; images
scale down to the screen (``max-width: 100%``); panel labels lie over the
image on wide screens and move under it on narrow ones; long code lines
scroll inside their box instead of widening the page.
"""

from __future__ import annotations

import html

from ._markup import inline, paragraphs

__all__ = ["CSS", "page", "figure_card", "COPY_SCRIPT"]

CSS = """
:root { --ink: #1d1d22; --muted: #5b5b66; --card: #fff; --line: #d9d9e0; }
* { box-sizing: border-box; }
body { margin: 0; font: 16px/1.55 system-ui, -apple-system, "Segoe UI", sans-serif;
       color: var(--ink); background: #f1f1f4; }
main, header, footer { max-width: 60em; margin: 0 auto; padding: 0 1em; }
header { padding-top: 1.5em; }
h1 { font-size: 1.9em; margin: 0.2em 0; }
h2 { margin: 2.2em 0 0.4em; border-bottom: 2px solid var(--line); padding-bottom: 0.2em; }
h3 { margin: 0 0 0.6em; font-size: 1.15em; }
p, li { overflow-wrap: anywhere; }
code { font: 0.9em/1.4 ui-monospace, "DejaVu Sans Mono", Menlo, monospace;
       background: #ececf1; padding: 0 0.2em; border-radius: 3px; }
nav ol { columns: 2 16em; padding-left: 1.4em; }
nav a { color: inherit; }
.card { background: var(--card); border: 1px solid var(--line); border-radius: 8px;
        padding: 1em; margin: 1.2em 0; min-width: 0; }
.frame { position: relative; display: inline-block; max-width: 100%; vertical-align: top; }
.frame img { display: block; max-width: 100%; height: auto; background: #222; }
.pixelated img { image-rendering: pixelated; }
.labels { position: absolute; inset: 0; display: grid; pointer-events: none;
          grid-template-columns: repeat(var(--cols), 1fr);
          grid-template-rows: repeat(var(--rows), 1fr); }
.labels span { align-self: start; justify-self: start; margin: 0.35em; max-width: calc(100% - 0.7em);
               font: 12px/1.3 ui-monospace, "DejaVu Sans Mono", monospace; color: #fff;
               background: rgba(0, 0, 0, 0.62); padding: 0.1em 0.35em; border-radius: 3px;
               overflow-wrap: anywhere; }
.meta { color: var(--muted); font-size: 0.85em; margin: 0.3em 0 0.8em; }
.compare { display: grid; grid-template-columns: 1fr 1fr; gap: 0.6em; margin-top: 0.6em; }
.compare figure { margin: 0; min-width: 0; }
.compare img { display: block; width: 100%; height: auto; }
.compare figcaption { color: var(--muted); font-size: 0.85em; }
.note { color: var(--muted); font-size: 0.9em; }
pre { margin: 0; padding: 0.8em; overflow-x: auto; border-radius: 6px;
      font: 13px/1.45 ui-monospace, "DejaVu Sans Mono", Menlo, monospace; }
pre.code { background: #23232a; color: #f0f0f4; max-width: 100%; }
pre code { background: none; padding: 0; font: inherit; color: inherit; border-radius: 0; }
pre.output { background: #f6f6ee; border: 1px solid #e4e4d4; margin: 0.6em 0; }
details { margin-top: 0.8em; }
summary { cursor: pointer; color: var(--muted); }
.codebar { display: flex; justify-content: flex-end; margin: 0.4em 0; }
button.copy { font: inherit; font-size: 0.85em; padding: 0.15em 0.7em; cursor: pointer; }
.error { white-space: pre-wrap; color: #a00; font: 12px/1.4 ui-monospace, monospace;
         background: #fff3f3; padding: 0.6em; border-radius: 6px; overflow-x: auto; }
@media (max-width: 640px) {
  body { font-size: 15px; }
  main, header, footer { padding: 0 0.5em; }
  .card { padding: 0.6em; border-radius: 6px; }
  .labels { position: static; margin-top: 0.3em; gap: 0.2em 0.4em; }
  .labels span { margin: 0; background: none; color: var(--muted); padding: 0;
                 font-size: 10px; }
  .compare { grid-template-columns: 1fr; }
  pre { font-size: 11.5px; }
}
"""

COPY_SCRIPT = """
document.querySelectorAll("button.copy").forEach(function (b) {
  b.addEventListener("click", function () {
    var code = document.getElementById(b.dataset.target).innerText;
    var done = function () { b.textContent = "copied"; };
    if (navigator.clipboard) { navigator.clipboard.writeText(code).then(done, function () {}); }
  });
});
"""


def page(title: str, header_html: str, body_html: str, footer_html: str = "") -> str:
    """A complete HTML document."""
    return ("<!doctype html>\n<html lang='en'><head><meta charset='utf-8'>"
            "<meta name='viewport' content='width=device-width, initial-scale=1'>"
            f"<title>{html.escape(title)}</title><style>{CSS}</style></head><body>"
            f"<header>{header_html}</header><main>{body_html}</main>"
            f"<footer>{footer_html}</footer><script>{COPY_SCRIPT}</script></body></html>\n")


def frame(src: str, width: int, height: int, alt: str, panels=(), columns: int = 1,
          pixelated: bool = False) -> str:
    """An image with its panel labels."""
    rows = max(1, -(-len(panels) // max(1, columns)))
    labels = "".join(f"<span>{html.escape(p)}</span>" for p in panels)
    cls = "frame pixelated" if pixelated else "frame"
    return (f'<div class="{cls}" style="--cols:{columns};--rows:{rows}">'
            f'<img src="{html.escape(src)}" width="{width}" height="{height}" '
            f'alt="{html.escape(alt)}" loading="lazy">'
            + (f'<div class="labels">{labels}</div>' if panels else "") + "</div>")


def figure_card(*, anchor: str, number: str, title: str, picture_html: str, meta: str,
                text: str, output: str, code: str, code_note: str, compare_html: str = "") -> str:
    """One figure: heading, picture (and comparison), explanation, output, program."""
    out = (f'<pre class="output">{html.escape(output.rstrip())}</pre>' if output.strip() else "")
    code_id = f"code-{anchor}"
    return (f'<article class="card" id="{html.escape(anchor)}">'
            f'<h3>{html.escape(number)} {inline(title)}</h3>{picture_html}'
            f'<p class="meta">{meta}</p>{compare_html}{paragraphs(text)}{out}'
            f'<details open><summary>{code_note}</summary>'
            f'<div class="codebar"><button class="copy" data-target="{code_id}">copy</button></div>'
            f'<pre class="code" id="{code_id}"><code>{html.escape(code)}</code></pre></details>'
            "</article>")
