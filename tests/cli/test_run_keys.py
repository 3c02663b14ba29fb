"""``texgl run --keys/--output/--fps/--size``: scripted input delivered as freeglut 3.4 on X11.

freeglut facts checked here (src/x11/fg_main_x11.c, fg_menu.c, fg_state.c of 3.4.0):
- a key with a character goes to the keyboard callback as (bytes of length 1,
  x, y), then the release to the keyboard-up callback; other keys to the
  special callbacks with GLUT_KEY_* codes; modifier keys themselves are
  special keys 0x70.. (freeglut 3.x); X reports the modifiers held before
  the event, so the Shift press has none and its release has Shift;
- glutGetModifiers is valid in keyboard, special, mouse and motion callbacks;
- a pointer move with a button held is motion, else passive motion;
- the wheel without a wheel callback is mouse buttons 3 (up) / 4 (down),
  pressed and released;
- a button with a menu attached opens the menu; the mouse callback does not
  see it; choosing closes the menu, then calls its callback, window current.
"""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from texgl.cli import main
from texgl.glut import input as glut_input

from .programs import FILTER_TOGGLE, TIMER_ANIMATION, write


def _run(capsys, *argv):
    status = main(["run", *map(str, argv)])
    out, err = capsys.readouterr()
    return status, out, err


def _log(out: str) -> list:
    return [line for line in out.splitlines() if line.split(" ", 1)[0] in {
        "reshape", "keyboard", "keyboard_up", "special", "special_up", "mouse", "motion",
        "passive", "entry", "visibility", "menu", "display"}]


@pytest.fixture
def toggle(tmp_path):
    return write(tmp_path, "toggle.py", FILTER_TOGGLE)


def test_keys_reach_the_callbacks_in_freeglut_order(toggle, capsys):
    keys = "l,up,shift+f1,L,ctrl+a,comma,space"
    status, out, err = _run(capsys, "--keys", keys, toggle)
    assert status == 0, err
    centre = "48 32"                      # the pointer starts at the window's centre
    assert _log(out) == [
        "reshape 96 64", "visibility 1",
        f"keyboard b'l' {centre} 0", f"keyboard_up b'l' {centre}",
        f"special 101 {centre} 0", f"special_up 101 {centre}",
        f"special 112 {centre} 0", f"special 1 {centre} 1", f"special_up 1 {centre}",
        f"special_up 112 {centre}",
        f"special 112 {centre} 0", f"keyboard b'L' {centre} 1", f"keyboard_up b'L' {centre}",
        f"special_up 112 {centre}",
        f"special 114 {centre} 0", f"keyboard b'\\x01' {centre} 2",
        f"keyboard_up b'\\x01' {centre}", f"special_up 114 {centre}",
        f"keyboard b',' {centre} 0", f"keyboard_up b',' {centre}",
        f"keyboard b' ' {centre} 0", f"keyboard_up b' ' {centre}",
    ]
    assert "nothing saved" in err             # no --output: said, not silent


def test_mouse_entries(toggle, capsys):
    keys = "click:left@10,20,drag:left@0,0-40,0,move@5,6,wheel:up@1,1,click:right@3,3"
    status, out, _ = _run(capsys, "--keys", keys, toggle)
    assert status == 0
    assert _log(out)[2:] == [
        "passive 10 20", "mouse 0 0 10 20 0", "mouse 0 1 10 20 0",
        "passive 0 0", "mouse 0 0 0 0 0", "motion 13 0", "motion 27 0", "motion 40 0",
        "mouse 0 1 40 0 0",                    # steps of at most 16 px
        "passive 5 6",
        "passive 1 1", "mouse 3 0 1 1 0", "mouse 3 1 1 1 0",
        "passive 3 3",                         # the right button opens the menu: no mouse call
    ]


def test_menu_choice_calls_the_menu_and_redisplays(toggle, tmp_path, capsys):
    out_png = tmp_path / "m.png"
    status, out, _ = _run(capsys, "--keys", "menu:right:1", "--output", out_png, toggle)
    assert status == 0
    assert "menu 1 1" in _log(out)
    img = np.asarray(Image.open(out_png))
    assert img[1, 1, :3].tolist() == [153, 26, 26]      # the new clear colour (0.6, 0.1, 0.1)


def test_frames_show_each_entry_and_held_frames_repeat(toggle, tmp_path, capsys):
    pattern = tmp_path / "f%02d.png"
    status, out, err = _run(capsys, "--keys", "l,up,l", "--output", pattern, toggle)
    assert status == 0, err
    frames = [np.asarray(Image.open(tmp_path / f"f{i:02d}.png")) for i in range(1, 5)]
    assert not (tmp_path / "f05.png").exists()          # --frames defaults to entries + 1
    assert not np.array_equal(frames[0], frames[1])     # 'l': NEAREST -> LINEAR
    assert np.array_equal(frames[1], frames[2])         # 'up' draws nothing: a held frame
    assert np.array_equal(frames[0], frames[3])         # 'l' again: back to NEAREST
    assert all(f[..., 3].min() == 255 for f in frames)  # opaque, as on screen
    assert all(str(tmp_path / f"f{i:02d}.png") in out for i in range(1, 5))


def test_gif_and_mp4_hold_every_frame(toggle, tmp_path, capsys):
    gif, mp4 = tmp_path / "a.gif", tmp_path / "a.mp4"
    assert _run(capsys, "--keys", "l,menu:right:2", "--fps", "10", "--output", gif, toggle)[0] == 0
    from PIL import ImageSequence
    pics = [np.asarray(f.convert("RGB")) for f in ImageSequence.Iterator(Image.open(gif))]
    assert len(pics) == 3 and Image.open(gif).info["duration"] == 100
    assert not np.array_equal(pics[0], pics[1]) and not np.array_equal(pics[1], pics[2])
    assert _run(capsys, "--keys", "l,menu:right:2", "--fps", "10", "--output", mp4, toggle)[0] == 0
    import imageio_ffmpeg
    reader = imageio_ffmpeg.read_frames(str(mp4))
    meta = next(reader)
    video = [np.frombuffer(f, np.uint8).reshape(64, 96, 3) for f in reader]
    assert meta["size"] == (96, 64) and meta["fps"] == 10 and len(video) == 3
    # H.264 is lossy (4:2:0 chroma blurs the checker's edges): each video frame is
    # nearest to the GIF's (exact) frame of the same number.
    for k, v in enumerate(video):
        err = [np.abs(v.astype(int) - g.astype(int)).mean() for g in pics]
        assert int(np.argmin(err)) == k and err[k] < 16


@pytest.mark.parametrize("fps,times", [("10", [0, 100, 200, 300, 400]),
                                       ("50", [0, 20, 40, 60, 80])])
def test_fps_sets_the_virtual_clock_of_timers_and_elapsed_time(tmp_path, capsys, fps, times):
    prog = write(tmp_path, "timer.py", TIMER_ANIMATION.replace("glutTimerFunc(100", "glutTimerFunc(10"))
    status, out, _ = _run(capsys, "--frames", "5", "--fps", fps, prog)
    assert status == 0
    assert [int(line.split()[1]) for line in _log(out)] == times


def test_size_overrides_the_window_size(toggle, tmp_path, capsys):
    out_png = tmp_path / "s.png"
    status, out, _ = _run(capsys, "--size", "40x30", "--keys", "resize:50x20", "--output", out_png,
                          toggle)
    assert status == 0
    assert _log(out)[0] == "reshape 40 30" and "reshape 50 20" in _log(out)
    assert np.asarray(Image.open(out_png)).shape == (20, 50, 4)


def test_environment_variables_are_aliases_and_the_command_line_wins(toggle, tmp_path, capsys,
                                                                     monkeypatch):
    monkeypatch.setenv("TEXGL_GLUT_KEYS", "l")
    monkeypatch.setenv("TEXGL_GLUT_OUTPUT", str(tmp_path / "env%d.png"))
    monkeypatch.setenv("TEXGL_GLUT_SIZE", "20x10")
    assert _run(capsys, toggle)[0] == 0
    assert sorted(p.name for p in tmp_path.glob("env*.png")) == ["env1.png", "env2.png"]
    assert np.asarray(Image.open(tmp_path / "env1.png")).shape == (10, 20, 4)
    status, out, _ = _run(capsys, "--keys", "up,up", toggle)
    assert status == 0 and (tmp_path / "env3.png").exists()      # --keys won: 3 frames


@pytest.mark.parametrize("var,value,message", [
    ("TEXGL_GLUT_FRAMES", "abc", "TEXGL_GLUT_FRAMES: 'abc' is not a number of frames"),
    ("TEXGL_GLUT_FRAMES", "0", "TEXGL_GLUT_FRAMES: 0 frames: expected an integer >= 1"),
    ("TEXGL_GLUT_FPS", "0", "TEXGL_GLUT_FPS: '0' is not a frame rate"),
    ("TEXGL_GLUT_FRAME_MS", "fast", "TEXGL_GLUT_FRAME_MS: 'fast' is not a frame time"),
    ("TEXGL_GLUT_SIZE", "300", "TEXGL_GLUT_SIZE: '300' is not a size (expected WIDTHxHEIGHT"),
    ("TEXGL_GLUT_KEYS", "l,,m", "TEXGL_GLUT_KEYS: entry 2 '' is not valid (empty: spell a literal "
                                "comma 'comma')"),
    ("TEXGL_GLUT_OUTPUT", "x.jpg", "TEXGL_GLUT_OUTPUT: 'x.jpg' is not an output texgl can write"),
    ("TEXGL_GLUT_KEEP_ALPHA", "maybe", "TEXGL_GLUT_KEEP_ALPHA: 'maybe' is not a switch"),
])
def test_bad_environment_values_are_one_line_errors(toggle, capsys, monkeypatch, var, value,
                                                    message):
    monkeypatch.setenv(var, value)
    status, out, err = _run(capsys, toggle)
    assert status == 2 and out == ""
    assert err.startswith(f"texgl run: error: {message}") and err.count("\n") == 1


def test_bad_environment_values_are_errors_outside_the_cli_too(monkeypatch):
    import texgl.GLUT as G
    monkeypatch.setenv("TEXGL_GLUT_FRAMES", "abc")
    G.glutInit()
    with pytest.raises(ValueError, match="TEXGL_GLUT_FRAMES: 'abc'"):
        G.glutCreateWindow(b"x")


@pytest.mark.parametrize("spec,message", [
    ("clik:left@1,2", "entry 1 'clik:left@1,2' is not valid; did you mean 'click:left@1,2'?"),
    ("l,up,f13", "entry 3 'f13' is not valid"),
    ("click:top@1,2", "entry 1 'click:top@1,2' is not valid (button 'top': expected left, "
                      "middle or right)"),
    ("wheel:sideways@1,1", "expected up or down"),
    ("drag:left@1,2", "entry 1 'drag:left@1,2' is not valid"),
    ("menu:right:0", "menu entries count from 1"),
    ("é€", "entry 1 'é€' is not valid"),
    ("", "has no entries"),
])
def test_bad_keys_entries_name_the_entry_and_the_valid_forms(spec, message):
    with pytest.raises(glut_input.KeySpecError) as e:
        glut_input.parse_keys(spec)
    assert message in str(e.value) and "valid forms: a character (l, +)" in str(e.value)
    assert "\n" not in str(e.value)


def test_a_bad_keys_entry_on_the_command_line(toggle, capsys):
    status, out, err = _run(capsys, "--keys", "l,escape,pgup", toggle)
    assert status == 2
    assert err.startswith("texgl run: error: --keys: entry 3 'pgup' is not valid; "
                          "did you mean 'page_up'?")


def test_frames_too_few_for_the_keys_is_an_error(toggle, capsys):
    status, _, err = _run(capsys, "--frames", "2", "--keys", "l,m", toggle)
    assert status == 2 and "--frames 2 ends before --keys entry 2 'm' shows" in err


def test_keys_spec_table():
    ev = glut_input.parse_keys("a, A, +, 1, esc, enter, tab, backspace, delete, page_down, insert, "
                               "drag:middle@-5,6-7,-8, move@3,4, wait, resize:10x20, menu:left:2/3")
    assert [(e.kind, e.value, e.modifiers) for e in ev] == [
        ("key", b"a", 0), ("key", b"A", 1), ("key", b"+", 1), ("key", b"1", 0),
        ("key", b"\x1b", 0), ("key", b"\r", 0), ("key", b"\t", 0), ("key", b"\x08", 0),
        ("key", b"\x7f", 0), ("special", 105, 0), ("special", 108, 0),
        ("drag", 1, 0), ("move", None, 0), ("wait", None, 0), ("resize", (10, 20), 0),
        ("menu", (0, (2, 3)), 0)]
    assert ev[11].points == ((-5, 6), (7, -8)) and ev[12].points == ((3, 4),)


def test_a_program_that_never_reaches_the_main_loop_is_reported(tmp_path, capsys):
    prog = write(tmp_path, "plain.py", "print('hello')\n")
    status, out, err = _run(capsys, "--output", tmp_path / "x.png", prog)
    assert status == 0 and "hello" in out
    assert "showed no GLUT frame" in err and not (tmp_path / "x.png").exists()
