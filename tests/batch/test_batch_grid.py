"""texgl.batch's grids, sizes and packaging, without a cluster."""

import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from texgl.batch.grid import GridError, check_size, expand_grid, parse_grid, parse_size

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("spec, grid", [
    ("angle=0:360:90", {"angle": [0, 90, 180, 270]}),
    ("angle=0:360:15,filter=nearest,linear",
     {"angle": list(range(0, 360, 15)), "filter": ["nearest", "linear"]}),
    ("bias=0:1:0.25", {"bias": [0.0, 0.25, 0.5, 0.75]}),
    ("bias=0:0.35:0.1", {"bias": [0.0, 0.1, 0.2, 0.3]}),        # no 0.30000000000000004
    ("n=3:0:-1", {"n": [3, 2, 1]}),
    ("x=1, 2.5, true, none, 'linear', '1:2'", {"x": [1, 2.5, True, None, "linear", "1:2"]}),
    ("a=1,b=2:4", {"a": [1], "b": [2, 3]}),
])
def test_parse_grid(spec, grid):
    assert parse_grid(spec) == grid


@pytest.mark.parametrize("spec, message", [
    ("", "empty"),
    ("angle=0:10:0", "step 0"),
    ("angle=5:0", "is empty"),
    ("angle=0:x", "is not a number"),
    ("angle=0:1:2:3", "start:stop"),
    ("a=1,,b=2", "empty item"),
    ("linear,a=1", "before any name="),
    ("a=1,a=2", "given twice"),
    ("1a=2", "not a parameter name"),
    ("renderer=1", "reserved"),
    ("a=", "has no value"),
    ("a=0:1e9:1e-3", "more than"),
])
def test_parse_grid_errors(spec, message):
    with pytest.raises(GridError, match=message):
        parse_grid(spec)


def test_expand_grid_order_and_forms():
    pts = expand_grid({"a": [1, 2], "b": "xy", "c": np.array([0.5, 1.5])})
    assert pts == [{"a": 1, "b": "xy", "c": 0.5}, {"a": 1, "b": "xy", "c": 1.5},
                   {"a": 2, "b": "xy", "c": 0.5}, {"a": 2, "b": "xy", "c": 1.5}]
    assert expand_grid([{"a": 1}, {"a": 2, "b": 3}]) == [{"a": 1}, {"a": 2, "b": 3}]
    assert expand_grid({"a": range(3)}) == [{"a": 0}, {"a": 1}, {"a": 2}]


@pytest.mark.parametrize("grid, exc, message", [
    ({}, GridError, "no parameters"),
    ([], GridError, "no points"),
    ({"a": []}, GridError, "has no values"),
    ({"a": {"x": 1}}, GridError, "got a dict"),
    ({"context": [1]}, GridError, "reserved"),
    ({"not ok": [1]}, GridError, "not a Python identifier"),
    ([{"a": 1}, 5], TypeError, "grid point 1 must be a dict"),
    ("a=1", TypeError, "dict of value lists or a list of dicts"),
    ({"a": np.zeros((2, 2))}, GridError, "1-D"),
])
def test_expand_grid_errors(grid, exc, message):
    with pytest.raises(exc, match=message):
        expand_grid(grid)


def test_sizes():
    assert parse_size("256x128") == (256, 128)
    assert parse_size("64X64") == (64, 64)
    for bad in ("256", "x", "0x10", "10x99999", "-1x5", "axb"):
        with pytest.raises(GridError, match="--size"):
            parse_size(bad)
    assert check_size((3, 4)) == (3, 4)
    with pytest.raises(TypeError, match="pair"):
        check_size(5)
    with pytest.raises(TypeError, match="width must be an integer"):
        check_size((2.5, 3))
    with pytest.raises(ValueError, match="height must be an integer 1..16384"):
        check_size((3, 0))


def test_import_texgl_never_imports_dask():
    code = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(ROOT)!r})
        import texgl, texgl.GL, texgl.GLU, texgl.GLUT, texgl.api, texgl.cli, texgl.gallery
        import texgl.batch, texgl.batch.grid, texgl.batch.tasks, texgl.batch.output
        texgl.cli.build_parser()
        heavy = sorted(m for m in sys.modules if m.split(".")[0] in ("dask", "distributed", "zarr", "tqdm"))
        print(heavy)
    """)
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == "[]"


def test_batch_extra_declared():
    import tomllib
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())
    extra = " ".join(meta["project"]["optional-dependencies"]["batch"])
    for dep in ("dask[distributed]", "zarr"):
        assert dep in extra
    assert any(d.startswith("tqdm") for d in meta["project"]["dependencies"])   # progress bars
    readme = (ROOT / "README.md").read_text()
    block = readme.split("<!-- test-command -->")[1].split("<!-- /test-command -->")[0]
    commands = [ln for ln in block.splitlines() if ln.strip().startswith("$")]
    assert len(commands) == 1 and ".[test,batch]" in commands[0]
