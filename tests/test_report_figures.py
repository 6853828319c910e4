"""The report a person reads: readable tables, appended sections, figures with labels inside."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.errors import InputError
from tango_planner.viz.figures import box_plots, trajectory_limits
from tango_planner.viz.report import (
    Section,
    append_sections,
    html_link,
    html_table,
    write_html_report,
)


def test_tables_have_no_empty_headers_and_no_python_reprs():
    t = html_table(["", ""], [["locked", {"panda_joint5": 0.0, "panda_joint6": 1.5707}],
                              ["ranks", [1, 8, 1]], ["ok", True], ["bound", None]])
    assert "<th>" not in t and "<thead>" not in t
    assert "{" not in t and "[" not in t and "'" not in t
    assert "panda_joint5: 0; panda_joint6: 1.571" in t and "1, 8, 1" in t
    assert "yes" in t and "n/a" in t
    t2 = html_table(["name", "value"], [["a", 1.23456789]])
    assert "<th>name</th>" in t2 and "1.235" in t2
    with pytest.raises(InputError, match="cells"):
        html_table(["a", "b"], [[1]])


def test_append_sections_adds_body_and_toc(tmp_path):
    p = write_html_report(tmp_path / "r.html", "T", [Section("One", "<p>1</p>", "one")])
    append_sections(p, [Section("Two <b>", html_link("view.html", "open"), "two")])
    text = open(p, encoding="utf-8").read()
    assert text.index('href="#one"') < text.index('href="#two"') < text.index("<p>1</p>")
    assert text.index("<p>1</p>") < text.index('<a href="view.html">open</a>')
    assert "Two &lt;b&gt;" in text and text.rstrip().endswith("</body></html>")
    (tmp_path / "x.html").write_text("<html>not ours</html>")
    with pytest.raises(InputError, match="not a report"):
        append_sections(tmp_path / "x.html", [])
    with pytest.raises(InputError, match="cannot read"):
        append_sections(tmp_path / "missing.html", [])


def _png(path):
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB"), dtype=np.int64)


def test_trajectory_limits_figure(tmp_path):
    t = np.linspace(0, 1, 200)
    v = np.column_stack([np.sin(np.pi * t), 0.5 * np.sin(np.pi * t)])
    a = np.gradient(v, t, axis=0)
    j = np.gradient(a, t, axis=0)
    lim = [np.array([1.0, 1.0]), np.array([4.0, 4.0]), np.array([12.0, 12.0])]
    out = trajectory_limits(t, [v, a, j], lim, tmp_path / "lim.png", names=["j1", "j2"],
                            title="test")
    img = _png(out)
    # nothing clipped: the figure has a white margin on every side (bbox_inches="tight")
    for edge in (img[:3], img[-3:], img[:, :3], img[:, -3:]):
        assert np.all(edge > 240)
    with pytest.raises(InputError, match="expected"):
        trajectory_limits(t, [v[:10], None, None], lim, tmp_path / "x.png", names=["j1", "j2"])


def test_box_plot_has_an_explaining_legend(tmp_path, monkeypatch):
    import matplotlib.figure

    seen = []
    orig = matplotlib.figure.Figure.legend

    def spy(self, *args, **kw):
        seen.extend(h.get_label() for h in kw.get("handles", []))
        return orig(self, *args, **kw)

    monkeypatch.setattr(matplotlib.figure.Figure, "legend", spy)
    rng = np.random.default_rng(0)
    data = {"tango": {"time": rng.random(20)}, "rrt": {"time": rng.random(20) + 1}}
    out = box_plots(data, tmp_path / "box.png", metrics=[("time", "time [s]")], title="x")
    assert any("median" in s for s in seen) and any("whiskers" in s for s in seen)
    img = _png(out)
    for edge in (img[:2], img[-2:], img[:, :2], img[:, -2:]):
        assert np.all(edge > 240)


def test_figures_and_reports_are_written_atomically(tmp_path):
    """One writer for every figure and page: whole file or the old one, mode 0644, no temp."""
    import os

    from tango_planner.viz.figures import _plt, _save_figure
    from tango_planner.viz.report import _write_atomic

    plt = _plt()
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    out = _save_figure(fig, tmp_path / "a.png", dpi=50)
    data = (tmp_path / "a.png").read_bytes()
    assert out == os.fspath(tmp_path / "a.png") and data.startswith(b"\x89PNG")
    assert (os.stat(out).st_mode & 0o777) == 0o644
    assert not plt.get_fignums()  # closed
    fig, _ = plt.subplots()
    _save_figure(fig, tmp_path / "b", dpi=50)  # no suffix: PNG
    assert (tmp_path / "b").read_bytes().startswith(b"\x89PNG")
    (tmp_path / "c.xyz").write_bytes(b"old")
    fig, _ = plt.subplots()
    with pytest.raises(ValueError, match="xyz"):
        _save_figure(fig, tmp_path / "c.xyz")
    assert (tmp_path / "c.xyz").read_bytes() == b"old" and not plt.get_fignums()
    with pytest.raises(OSError):
        _save_figure(plt.subplots()[0], tmp_path / "missing" / "d.png")
    assert not plt.get_fignums()
    _write_atomic(tmp_path / "v.html", "<p>é</p>", "the view")
    assert (tmp_path / "v.html").read_text(encoding="utf-8") == "<p>é</p>"
    (tmp_path / "dir.html").mkdir()
    with pytest.raises(InputError, match="cannot write the view to"):
        _write_atomic(tmp_path / "dir.html", "x", "the view")
    with pytest.raises(InputError, match="cannot write the report to"):
        write_html_report(tmp_path / "dir.html", "T", [])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.png", "b", "c.xyz", "dir.html",
                                                          "v.html"]
