"""By hand: the texgl.notebook widget in JupyterLab in headless Chromium (not collected by pytest).

::

    apt-get install chromium && pip install jupyterlab playwright "texgl[notebook]"
    python tests/manual/notebook_browser.py [OUT_DIR]

Starts JupyterLab on 127.0.0.1, opens a notebook whose cell runs
``texgl.notebook.run("toggle.py")`` (the CLI tests' filter-toggle program),
clicks the widget and types ``l``, and compares the widget's pixels with
``texgl run --keys l`` frames 1 and 2: each shown frame must be nearest to the
run frame of the same state (not pixel-exact: the widget's CSS frame has
rounded corners and the browser resizes the widget to its element).  Screenshots go to OUT_DIR
(default: a temporary directory).  Exits 0 when both frames match that way.

Too heavy for the suite (a browser, a Jupyter server, ~300 MB of packages),
so it is run by hand; tests/cli/test_notebook.py covers the kernel's half.
"""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from tests.cli.programs import FILTER_TOGGLE, write  # noqa: E402

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _notebook(path: Path) -> None:
    cell = ("import sys\nsys.path.insert(0, %r)\nfrom texgl import notebook\n"
            "w = notebook.run('toggle.py')\nw" % str(ROOT))
    nb = {"cells": [{"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [],
                     "source": cell}],
          "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                      "language": "python"}},
          "nbformat": 4, "nbformat_minor": 5}
    path.write_text(json.dumps(nb))


def main(out: Path) -> int:
    from playwright.sync_api import sync_playwright
    work = Path(tempfile.mkdtemp())
    write(work, "toggle.py", FILTER_TOGGLE)
    _notebook(work / "check.ipynb")
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    subprocess.run([sys.executable, "-m", "texgl.cli", "run", "--keys", "l", "--output",
                    str(work / "ref%d.png"), "toggle.py"], cwd=work, env=env, check=True,
                   capture_output=True)
    ref = [np.asarray(Image.open(work / f"ref{i}.png").convert("RGB")) for i in (1, 2)]
    port, token = _free_port(), "texgl-check"
    server = subprocess.Popen([sys.executable, "-m", "jupyter", "lab", "--no-browser",
                               f"--port={port}", "--ip=127.0.0.1", f"--ServerApp.token={token}",
                               f"--ServerApp.root_dir={work}", "--allow-root"],
                              cwd=work, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    ok = False
    try:
        time.sleep(6)
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=CHROMIUM_FLAGS)
            page = browser.new_page(viewport={"width": 1200, "height": 800}, device_scale_factor=1)
            page.goto(f"http://127.0.0.1:{port}/lab/tree/check.ipynb?token={token}")
            page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=120_000)
            time.sleep(3)
            page.click(".jp-Cell .jp-InputArea-editor")
            page.keyboard.press("Shift+Enter")
            img = page.wait_for_selector("img.renderview-view", timeout=180_000)

            def shot(name):
                time.sleep(2.0)                 # past jupyter_rfb's lossless redraw (0.3 s)
                path = out / name
                img.screenshot(path=str(path))
                return np.asarray(Image.open(path).convert("RGB"))

            first = shot("widget_frame1.png")
            page.screenshot(path=str(out / "page_frame1.png"))
            box = img.bounding_box()
            page.mouse.move(box["x"] + 20, box["y"] + 30)
            page.mouse.click(box["x"] + 20, box["y"] + 30, button="middle")
            page.keyboard.press("l")
            second = shot("widget_frame2.png")
            page.screenshot(path=str(out / "page_frame2.png"))
            browser.close()
        # Not pixel-exact: the widget draws the frame inside a CSS border with rounded
        # corners, and the browser resizes the widget to its element's size (the program
        # gets a reshape).  So compare the centre: each shown frame must be nearer to
        # the texgl run frame of the same state than to the other one.
        def centre(a):
            return a[8:56, 12:84].astype(int)

        def err(a, b):
            return float(np.abs(centre(a) - centre(b)).mean())
        e = [[err(got, want) for want in ref] for got in (first, second)]
        for k in range(2):
            print(f"shown frame {k + 1}: mean error {e[k][0]:.1f} to run frame 1, "
                  f"{e[k][1]:.1f} to run frame 2")
        ok = e[0][0] < e[0][1] and e[1][1] < e[1][0]
    finally:
        server.terminate()
        server.wait(timeout=30)
    print(f"screenshots in {out}")
    return 0 if ok else 1


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp())
    out.mkdir(parents=True, exist_ok=True)
    sys.exit(main(out))
