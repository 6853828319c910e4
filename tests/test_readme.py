"""README.md runs as written: its Python blocks and every ``tango`` line of its Usage block.

Each Python block runs on its own in a fresh interpreter in a temporary folder; the Usage block's
``tango ...`` lines run in order (later lines use the files of earlier ones) in another
temporary folder, through ``python -m tango_planner.cli`` of this interpreter. Both are bounded
in time. The helpers that read the README are tested too, so a block cannot silently drop out.
"""

from __future__ import annotations

import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"
TIMEOUT_S = 180


def code_blocks(text: str) -> list[tuple[str, str, str]]:
    """``(language, code, section heading)`` of every fenced block, in order."""
    out = []
    heading = ""
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("#"):
            heading = line.lstrip("#").strip()
        m = re.match(r"^```(\w*)\s*$", line)
        if m:
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            if j == len(lines):
                raise AssertionError(f"README.md: unclosed code block at line {i + 1}")
            out.append((m.group(1), "\n".join(lines[i + 1 : j]) + "\n", heading))
            i = j
        i += 1
    return out


def shell_commands(code: str) -> list[list[str]]:
    """The commands of a bash block: continuation lines joined, comments dropped."""
    joined = re.sub(r"\\\n", " ", code)
    cmds = []
    for line in joined.splitlines():
        argv = shlex.split(line, comments=True)
        if argv:
            cmds.append(argv)
    return cmds


def _env() -> dict[str, str]:
    env = dict(os.environ)
    src = str(Path(__file__).resolve().parents[1] / "src")
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    env.setdefault("OMP_NUM_THREADS", "1")
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    env["MPLBACKEND"] = "Agg"
    return env


BLOCKS = code_blocks(README.read_text(encoding="utf-8"))
PYTHON_BLOCKS = [code for lang, code, _ in BLOCKS if lang == "python"]
USAGE = [code for lang, code, head in BLOCKS if lang == "bash" and head == "Usage"]


def test_readers_find_blocks_and_commands():
    text = "# A\n```bash\ntango x --y 1 \\\n   --z 2  # note\n\n```\n## B\n```python\nx = 1\n```\n"
    assert code_blocks(text) == [("bash", "tango x --y 1 \\\n   --z 2  # note\n\n", "A"),
                                 ("python", "x = 1\n", "B")]
    assert shell_commands(code_blocks(text)[0][1]) == [["tango", "x", "--y", "1", "--z", "2"]]
    with pytest.raises(AssertionError, match="unclosed"):
        code_blocks("```python\nx = 1\n")
    # the README has what the tests below run
    assert len(PYTHON_BLOCKS) >= 2
    assert len(USAGE) == 1
    assert len(shell_commands(USAGE[0])) >= 6


def test_usage_lines_are_tango_commands_without_shell_syntax():
    for argv in shell_commands(USAGE[0]):
        assert argv[0] == "tango", argv
        assert not {"|", "||", "&&", ";", ">", "<"} & set(argv), argv
        assert not any("|" in a for a in argv), f"'|' would be a shell pipe: {argv}"


@pytest.mark.parametrize("index", range(len(PYTHON_BLOCKS)))
def test_python_block_runs(index, tmp_path):
    script = tmp_path / f"readme_block_{index}.py"
    script.write_text(PYTHON_BLOCKS[index], encoding="utf-8")
    proc = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=_env(),
                          capture_output=True, text=True, timeout=TIMEOUT_S, check=False)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert proc.stdout.strip(), "the block should print its result"


def test_usage_block_runs_in_order(tmp_path):
    for argv in shell_commands(USAGE[0]):
        cmd = [sys.executable, "-m", "tango_planner.cli", *argv[1:]]
        proc = subprocess.run(cmd, cwd=tmp_path, env=_env(), capture_output=True, text=True,
                              timeout=TIMEOUT_S, check=False)
        assert proc.returncode == 0, f"{shlex.join(argv)} exited {proc.returncode}:\n" \
                                     f"{proc.stderr[-3000:]}"
        assert proc.stdout.strip(), f"{shlex.join(argv)} printed nothing"
    # the files the lines promise exist
    for name in ("planar3.tmap", "traj.csv", "traj.png", "tango-demo-quick/report.html"):
        assert (tmp_path / name).is_file(), name


# Documents that exist only outside the repository (a development workspace); a docstring that
# cites them points nowhere for a user. Modules another branch is rewriting keep theirs until then
# (each entry must still cite one: remove it once fixed).
OUTSIDE_DOCS = re.compile(r"DESIGN(\.md)?\b|api-notes|tt-notes|shared/|notes/|STYLE\.md")
PENDING_OUTSIDE: set[str] = set()


def test_no_docstring_cites_a_document_outside_the_repository():
    root = Path(__file__).resolve().parents[1]
    citing = set()
    for path in sorted((root / "src" / "tango_planner").rglob("*.py")):
        if OUTSIDE_DOCS.search(path.read_text(encoding="utf-8")):
            citing.add(path.relative_to(root / "src" / "tango_planner").as_posix())
    for path in [root / "README.md", *sorted((root / "docs").glob("*.md")),
                 *sorted((root / "tests").glob("*.py")), *sorted((root / "tools").glob("*.py"))]:
        if path.name != "test_readme.py" and OUTSIDE_DOCS.search(path.read_text("utf-8")):
            citing.add(path.relative_to(root).as_posix())
    assert citing - PENDING_OUTSIDE == set()
    assert PENDING_OUTSIDE <= citing, f"fixed, remove: {sorted(PENDING_OUTSIDE - citing)}"


def test_readme_links_resolve():
    root = README.parent
    links = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", README.read_text(encoding="utf-8"))
    local = [link for link in links if "://" not in link]
    assert local, "the README links to docs/results.md and its figures"
    missing = [link for link in local if not (root / link).exists()]
    assert missing == []


# The README's other bash blocks (batch queries, Dask builds), run as a user would paste them:
# in bash, in a fresh folder, with `tango` and `dask` on PATH. The set-up block (`make ...`) is
# what .ci/run itself does, so it is not run again here.
OTHER_BASH = [(head, code) for lang, code, head in BLOCKS
              if lang == "bash" and head != "Usage" and not code.lstrip().startswith("make ")]
#: Files each block promises (checked after it ran).
OTHER_BASH_FILES = {"Planning service": ("results.jsonl",),
                    "Parallel and distributed builds (local processes, Dask)":
                        ("planar3-dask.tmap", "planar3-cluster.tmap")}


def test_other_bash_blocks_are_known():
    assert {head for head, _ in OTHER_BASH} == set(OTHER_BASH_FILES)


@pytest.mark.parametrize("head, code", OTHER_BASH, ids=[h.split()[0] for h, _ in OTHER_BASH])
def test_other_bash_block_runs(head, code, tmp_path):
    import signal
    import stat

    bindir = tmp_path / "bin"
    bindir.mkdir()
    shim = bindir / "tango"
    shim.write_text(f'#!/bin/sh\nexec "{sys.executable}" -m tango_planner.cli "$@"\n')
    shim.chmod(shim.stat().st_mode | stat.S_IXUSR)
    env = _env()
    env["PATH"] = os.pathsep.join([str(bindir), str(Path(sys.executable).parent),
                                   env.get("PATH", "")])
    work = tmp_path / "work"
    work.mkdir()
    proc = subprocess.Popen(["bash", "-e", "-c", code], cwd=work, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    try:
        _out, err = proc.communicate(timeout=TIMEOUT_S)
    finally:  # whatever the block started in the background goes with it
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert proc.returncode == 0, f"{head}: exit {proc.returncode}\n{err[-3000:]}"
    for name in OTHER_BASH_FILES[head]:
        assert (work / name).is_file(), name
    if head == "Planning service":
        lines = [json.loads(x) for x in (work / "results.jsonl").read_text().splitlines()]
        assert [d["id"] for d in lines] == ["a", "b"]
        assert all(d["status"] == "solved" for d in lines), [d["message"] for d in lines]
