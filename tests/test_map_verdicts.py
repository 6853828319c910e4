"""Two-level map checks (issue 26): integrity on every load, the density re-derived once per
content.

The verdict memory (:mod:`tango_planner.mapping.verified`) may skip only the re-derivation, and
only for content that passed it before: an edited file has another content digest, a verdict
never switches the integrity checks off, an untrusted memory is ignored.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from tango_planner.cli import main
from tango_planner.errors import MapFormatError
from tango_planner.io.mapfile import read_archive_content
from tango_planner.mapping import load_map, save_map
from tango_planner.mapping import verified as vmod
from tango_planner.mapping.loading import check_map_file, file_sha256, load_map_checked
from tango_planner.mapping.validate import CHECKS_VERSION, check_map
from test_hostile_maps import (
    GAMMA,
    SEEDS,
    get_key,
    mutated,
    read_entries,
    replace_array,
    write_entries,
)


@pytest.fixture()
def memory(tmp_path, monkeypatch):
    """A fresh, private verdict directory for one test."""
    d = tmp_path / "verified"
    monkeypatch.setenv(vmod.ENV_VAR, str(d))
    return d


@pytest.fixture()
def gamma_edited(tiny_map_path, tmp_path):
    """The tiny map with γ × 1.05 and every checksum recomputed: passes integrity, not the
    re-derivation (boundary obstacles become safe)."""
    manifest, _ = read_entries(tiny_map_path)
    return mutated(tiny_map_path, tmp_path / "g.tmap", GAMMA, get_key(manifest, GAMMA) * 1.05)


def _digest(path: Path) -> str:
    return read_archive_content(path).content_sha256


def test_first_load_checks_in_full_later_loads_remember(tiny_map_path, memory):
    first = load_map_checked(tiny_map_path)
    assert first.derived == "checked" and first.derived_cpu_s > 0
    assert first.verdict_file == str(memory / f"{first.content_sha256}.json")
    doc = json.loads(Path(first.verdict_file).read_text())
    assert doc["verdict"] == "ok" and doc["checks"] == CHECKS_VERSION
    assert doc["content_sha256"] == first.content_sha256 == _digest(tiny_map_path)
    again = load_map_checked(tiny_map_path)
    assert again.derived == "remembered" and again.derived_cpu_s == 0.0
    assert again.verdict_file is None
    # the remembered load gives the same map, and that map passes the full check
    check_map(again.map)
    np.testing.assert_array_equal(again.map.graph.edges, first.map.graph.edges)
    assert load_map_checked(tiny_map_path, verify="full").derived == "checked"


def test_consistent_edit_is_refused_although_the_original_was_verified(
        tiny_map_path, gamma_edited, memory):
    assert load_map_checked(tiny_map_path).derived == "checked"
    assert _digest(gamma_edited) != _digest(tiny_map_path)
    with pytest.raises(MapFormatError, match=r"density"):
        load_map(gamma_edited)
    assert not vmod.is_verified(_digest(gamma_edited))  # a failed check records nothing


def test_the_verdict_follows_content_not_container(tiny_map_path, tmp_path, memory):
    """The same content re-zipped (stored instead of deflated: other file bytes) is the same
    content digest, so its verdict is reused."""
    load_map(tiny_map_path)
    copy = tmp_path / "stored.tmap"
    with zipfile.ZipFile(tiny_map_path) as src, zipfile.ZipFile(copy, "w",
                                                               zipfile.ZIP_STORED) as dst:
        for info in src.infolist():
            dst.writestr(info.filename, src.read(info.filename))
    assert file_sha256(copy) != file_sha256(tiny_map_path)
    assert load_map_checked(copy).derived == "remembered"


def test_a_verdict_never_switches_off_the_integrity_checks(tiny_map_path, tmp_path, memory):
    """Even a verdict planted for a hostile file's own digest leaves NaN, shapes, seeds outside
    their regions and regions outside the box refused on every load."""
    manifest, entries = read_entries(tiny_map_path)
    seeds = np.load(__import__("io").BytesIO(entries[f"arrays/{SEEDS}.npy"]))
    cases = {"nan": (lambda s: s.__setitem__((0, 0), np.nan), r"finite"),
             "outside": (lambda s: s.__setitem__(0, s[0] + 10.0), r"not inside its region")}
    for name, (edit, match) in cases.items():
        bad = seeds.copy()
        edit(bad)
        m, e = json.loads(json.dumps(manifest)), dict(entries)
        replace_array(m, e, SEEDS, bad)
        out = write_entries(tmp_path / f"{name}.tmap", m, e)
        assert vmod.record_verified(_digest(out)) is not None  # planted
        with pytest.raises(MapFormatError, match=match):
            load_map(out)


def test_a_verdict_skips_only_the_rederivation(gamma_edited, memory, capsys):
    """The trust boundary, stated as a test: a planted verdict (someone who can write the
    user's private cache) makes a consistently edited γ load; `tango check` and
    verify='full' still refuse it, and an unplanted one is refused on first load."""
    assert vmod.record_verified(_digest(gamma_edited)) is not None
    assert load_map_checked(gamma_edited).derived == "remembered"
    with pytest.raises(MapFormatError, match=r"density"):
        load_map(gamma_edited, verify="full")
    assert main(["check", str(gamma_edited)]) == 1
    assert "map refused" in capsys.readouterr().err


def test_untrusted_or_foreign_memory_is_ignored(tiny_map_path, memory):
    digest = check_map_file(tiny_map_path).content_sha256
    entry = memory / f"{digest}.json"
    assert vmod.is_verified(digest)
    os.chmod(entry, 0o666)  # writable by others
    assert not vmod.is_verified(digest)
    os.chmod(entry, 0o600)
    os.chmod(memory, 0o777)  # a directory others can write to
    assert not vmod.is_verified(digest)
    assert vmod.record_verified(digest) is None
    os.chmod(memory, 0o700)
    doc = json.loads(entry.read_text())
    for change in ({"checks": CHECKS_VERSION + 1}, {"verdict": "refused"},
                   {"content_sha256": "0" * 64}, {"format": "other"}):
        entry.write_text(json.dumps({**doc, **change}))
        assert not vmod.is_verified(digest), change
    entry.write_text("not json")
    assert not vmod.is_verified(digest)
    entry.unlink()
    other = memory / "elsewhere.json"
    other.write_text(json.dumps(doc))
    entry.symlink_to(other)  # a verdict file must not be a link
    assert not vmod.is_verified(digest)
    with pytest.raises(ValueError, match="64 lowercase hex"):
        vmod.is_verified("../../etc/passwd")


@pytest.mark.parametrize("value", ["off", "", "0"])
def test_memory_off_rederives_every_load(tiny_map_path, monkeypatch, value):
    monkeypatch.setenv(vmod.ENV_VAR, value)
    assert vmod.cache_dir() is None
    for _ in range(2):
        res = load_map_checked(tiny_map_path)
        assert res.derived == "checked" and res.verdict_file is None


def test_default_location_follows_xdg(monkeypatch, tmp_path):
    monkeypatch.delenv(vmod.ENV_VAR, raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert vmod.cache_dir() == tmp_path / "tango-planner" / "verified"
    monkeypatch.delenv("XDG_CACHE_HOME")
    assert vmod.cache_dir() == Path.home() / ".cache" / "tango-planner" / "verified"


def test_memory_is_bounded_least_recently_used_out(memory, monkeypatch):
    monkeypatch.setattr(vmod, "MAX_ENTRIES", 3)
    digests = [f"{i:064x}" for i in range(5)]
    for i, d in enumerate(digests[:3]):
        vmod.record_verified(d)
        os.utime(memory / f"{d}.json", (1000 + i, 1000 + i))
    assert vmod.is_verified(digests[0])  # used now: the most recent
    for d in digests[3:]:
        vmod.record_verified(d)
    kept = sorted(p.stem for p in memory.glob("*.json"))
    assert kept == sorted([digests[0], digests[3], digests[4]])
    assert not any(p.name.endswith(".tmp") for p in memory.iterdir())


def test_tango_check_cli(tiny_map_path, gamma_edited, tmp_path, memory, capsys):
    assert main(["check", str(tiny_map_path), "--json", "--no-record"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["ok"] is True and out["error"] is None and out["verdict_file"] is None
    assert out["sha256"] == file_sha256(tiny_map_path)
    assert out["content_sha256"] == _digest(tiny_map_path)
    assert set(out["cpu_s"]) == {"read", "integrity", "derived"} and out["cpu_s"]["derived"] > 0
    assert not memory.exists() or not any(memory.iterdir())
    assert main(["check", str(tiny_map_path)]) == 0
    assert "ok (planar3" in capsys.readouterr().out
    assert vmod.is_verified(_digest(tiny_map_path))
    assert main(["check", str(gamma_edited), "--json"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["ok"] is False and "density" in out["error"]
    truncated = tmp_path / "t.tmap"
    truncated.write_bytes(tiny_map_path.read_bytes()[:500])
    assert main(["check", str(truncated)]) == 1
    assert main(["check", str(tmp_path / "missing.tmap")]) == 2


def test_tango_build_checks_its_map_once_and_remembers(tmp_path, memory, capsys):
    out = tmp_path / "b.tmap"
    argv = ["build", "planar3", "-o", str(out), "--seed", "3", "--quiet", "--json",
            "--bins", "32", "--n-good", "2000", "--n-bad", "2000", "--n-seeds", "40",
            "--n-obstacles", "1000", "--max-regions", "6", "--workers", "1"]
    assert main(argv) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["verified"] is True and info["content_sha256"] == _digest(out)
    assert vmod.is_verified(info["content_sha256"])
    assert load_map_checked(out).derived == "remembered"


def test_saved_again_unchanged_content_keeps_its_verdict(tiny_map, tmp_path, memory):
    """save_map writes deterministic bytes: saving a loaded map again gives the same digest."""
    a, b = tmp_path / "a.tmap", tmp_path / "b.tmap"
    save_map(tiny_map, a)
    save_map(tiny_map, b)
    assert _digest(a) == _digest(b)
    load_map(a)
    assert load_map_checked(b).derived == "remembered"


def _modules_after(code: str, env_extra: dict[str, str]) -> set[str]:
    env = {**os.environ, **env_extra}
    res = subprocess.run([sys.executable, "-c", code + "\nimport sys, json\n"
                          "print(json.dumps(sorted(sys.modules)))"],
                         capture_output=True, text=True, env=env, check=True)
    return set(json.loads(res.stdout.strip().splitlines()[-1]))


#: Packages the commands below never need (they load where they are used). A query still
#: imports scipy.sparse for the line-graph Dijkstra, which pulls numpy.testing, hence
#: importlib.metadata and socket, along.
HEAVY = ("matplotlib", "toppra", "ompl", "dask", "distributed", "meshcat", "yaml", "httpx",
         "numba", "llvmlite",
         "scipy.optimize", "scipy.spatial", "scipy.special", "scipy.stats", "scipy.interpolate",
         "multiprocessing", "concurrent.futures.process")


def _heavy(mods: set[str]) -> list[str]:
    return sorted(m for m in mods if any(m == h or m.startswith(h + ".") for h in HEAVY))


def test_help_imports_no_subcommand_nor_numpy():
    mods = _modules_after("import contextlib, io\nfrom tango_planner.cli import main\n"
                          "with contextlib.redirect_stdout(io.StringIO()):\n"
                          "    try:\n        main(['--help'])\n"
                          "    except SystemExit:\n        pass", {})
    assert "tango_planner.cli" in mods
    assert "numpy" not in mods and "importlib.metadata" not in mods
    assert not any(m.startswith("tango_planner.cli.") for m in mods)


def test_loading_a_verified_map_imports_no_scipy(tiny_map_path):
    load_map(tiny_map_path)  # the verdict (in the session's memory, inherited by the child)
    mods = _modules_after(f"from tango_planner.mapping import load_map\n"
                          f"load_map({str(tiny_map_path)!r})", {})
    assert not any(m == "scipy" or m.startswith("scipy.") for m in mods)
    assert _heavy(mods) == []


def test_a_cold_plan_imports_only_what_it_needs(tiny_map, tiny_map_path):
    load_map(tiny_map_path)  # verdict remembered, as after `tango build`
    s, g = tiny_map.regions[0].seed, tiny_map.regions[-1].seed
    mods = _modules_after(
        "import contextlib, io\nfrom tango_planner.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        f"    code = main(['plan', {str(tiny_map_path)!r}, '--start', "
        f"{','.join(map(repr, map(float, s)))!r}, '--goal', "
        f"{','.join(map(repr, map(float, g)))!r}, '--json'])\n"
        "assert code == 0, code", {})
    assert "tango_planner.planning.session" in mods
    assert _heavy(mods) == []
