"""The one atomic writer (io/atomic.py): text, bytes and figures replace the target whole."""

from __future__ import annotations

import os
import stat

import pytest

from tango_planner.io.atomic import atomic_output, save_figure, write_bytes, write_text


def _no_temp_files(folder) -> bool:
    return not [p for p in os.listdir(folder) if p.endswith(".tmp")]


def test_write_text_replaces_the_file_and_sets_the_mode(tmp_path):
    p = tmp_path / "out.txt"
    p.write_text("old content that is longer\n")
    write_text(p, "néw\n")
    assert p.read_bytes() == "néw\n".encode()
    assert stat.S_IMODE(p.stat().st_mode) == 0o644
    assert _no_temp_files(tmp_path)


def test_write_bytes_follows_a_symlink_and_keeps_it(tmp_path):
    target = tmp_path / "real.bin"
    target.write_bytes(b"x")
    link = tmp_path / "link.bin"
    link.symlink_to(target)
    write_bytes(link, b"\x00\x01", mode=0o600)
    assert link.is_symlink()
    assert target.read_bytes() == b"\x00\x01"
    assert stat.S_IMODE(target.stat().st_mode) == 0o600


def test_failed_write_leaves_the_old_file_and_no_temp_file(tmp_path):
    p = tmp_path / "keep.txt"
    p.write_text("old")
    with pytest.raises(RuntimeError), atomic_output(p) as fh:
        fh.write(b"partial")
        raise RuntimeError("interrupted")
    assert p.read_text() == "old"
    assert _no_temp_files(tmp_path)


def test_missing_folder_is_an_oserror(tmp_path):
    with pytest.raises(OSError):
        write_text(tmp_path / "nope" / "a.txt", "x")


def test_save_figure_format_from_suffix(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    ax.plot([0, 1], [1, 0])
    try:
        save_figure(fig, tmp_path / "f.png", dpi=50)
        save_figure(fig, tmp_path / "f.svg")
        save_figure(fig, tmp_path / "noext")
    finally:
        plt.close(fig)
    assert (tmp_path / "f.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in (tmp_path / "f.svg").read_bytes()[:400]
    assert (tmp_path / "noext").read_bytes()[:4] == b"\x89PNG"
    assert _no_temp_files(tmp_path)
