"""Run the README's code blocks in order, in one fresh folder, as a user pastes them.

Usage (from the repository root, with the environment's ``tango`` and ``python`` first on PATH)::

    PATH=/work/main/.venv/bin:$PATH PYTHONPATH=$PWD/src python tools/readme_blocks.py [README.md]
    python tools/readme_blocks.py --list        # the blocks, and which are skipped

Blocks fenced as ```bash, ```sh or ```console run in bash (``set -e``; in a ```console block only
the ``$ ``-prefixed lines are commands); ```python blocks run in a fresh interpreter (``python``
from PATH). Every block runs in the same temporary folder, top to bottom, so a later block sees the
files of the earlier ones — and collides with them, as it would for a user. The run stops at the
first block that fails (exit status 1) and prints its output. Other fences (```text, plain ```)
are shown, not run. A block that is too slow for a quick run is marked in the README with an HTML
comment on the line before its fence::

    <!-- readme-run: skip (takes ~20 min) -->

Whatever a block started in the background (``cmd &``) is stopped when the block ends.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

RUN_LANGS = {"bash": "shell", "sh": "shell", "console": "console", "python": "python"}
SKIP_MARK = re.compile(r"^<!--\s*readme-run:\s*skip\b(?P<why>.*?)-->\s*$")
FENCE = re.compile(r"^```(\w*)\s*$")


@dataclass(frozen=True)
class Block:
    """One fenced code block of the README."""

    line: int  # 1-based line of the opening fence
    lang: str
    code: str
    heading: str
    skip: str | None  # the reason given by a `readme-run: skip` mark, or None

    @property
    def kind(self) -> str | None:
        """``"shell"``, ``"console"``, ``"python"``, or None for a block that is not run."""
        return RUN_LANGS.get(self.lang)


def read_blocks(text: str) -> list[Block]:
    """Every fenced block of ``text``, in order, with its heading and skip mark.

    Raises
    ------
    ValueError
        A fence is not closed.
    """
    lines = text.splitlines()
    blocks: list[Block] = []
    heading, i = "", 0
    while i < len(lines):
        if lines[i].startswith("#"):
            heading = lines[i].lstrip("#").strip()
        m = FENCE.match(lines[i])
        if m:
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            if j == len(lines):
                raise ValueError(f"unclosed code block at line {i + 1}")
            k = i - 1
            while k >= 0 and not lines[k].strip():
                k -= 1
            mark = SKIP_MARK.match(lines[k]) if k >= 0 else None
            skip = (mark.group("why").strip(" ()") or "marked") if mark else None
            blocks.append(Block(i + 1, m.group(1), "\n".join(lines[i + 1:j]) + "\n", heading,
                                skip))
            i = j
        i += 1
    return blocks


def console_commands(code: str) -> str:
    """The commands of a ```console block: its ``$ `` lines, with their continuation lines."""
    out, cont = [], False
    for line in code.splitlines():
        if line.startswith("$ "):
            out.append(line[2:])
        elif cont:
            out.append(line)
        else:
            continue
        cont = line.rstrip().endswith("\\")
    return "\n".join(out) + "\n"


def run_block(block: Block, folder: Path, timeout_s: float) -> subprocess.CompletedProcess[str]:
    """Run one block in ``folder``; whatever it left running in the background is killed."""
    if block.kind == "python":
        script = folder / f".readme_block_{block.line}.py"
        script.write_text(block.code, encoding="utf-8")
        argv = ["python", str(script)]
    else:
        code = console_commands(block.code) if block.kind == "console" else block.code
        argv = ["bash", "-e", "-c", code]
    proc = subprocess.Popen(argv, cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        out, err = "", f"timed out after {timeout_s:g} s"
        proc.returncode = -1
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait()
    return subprocess.CompletedProcess(argv, proc.returncode, out, err)


def _first_line(block: Block) -> str:
    for line in block.code.splitlines():
        if line.strip() and not line.lstrip().startswith("#"):
            return line.strip()[:70]
    return ""


def main(argv: list[str] | None = None) -> int:
    """Run (or list) the README's blocks; returns the exit status."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("readme", nargs="?", default=str(Path(__file__).parents[1] / "README.md"))
    ap.add_argument("--list", action="store_true", help="list the blocks, run nothing")
    ap.add_argument("--timeout", type=float, default=900.0,
                    help="time limit per block, s (default 900)")
    ap.add_argument("--keep", action="store_true", help="keep the temporary folder")
    args = ap.parse_args(argv)
    blocks = read_blocks(Path(args.readme).read_text(encoding="utf-8"))
    if args.list:
        for b in blocks:
            state = "not run" if b.kind is None else (f"skip: {b.skip}" if b.skip else "run")
            print(f"line {b.line:4d}  {b.lang or '-':8s} {state:40s} [{b.heading}] "
                  f"{_first_line(b)}")
        return 0
    folder = Path(tempfile.mkdtemp(prefix="readme-blocks-"))
    print(f"folder: {folder}")
    env_note = subprocess.run(["bash", "-c", "command -v tango python"], capture_output=True,
                              text=True, check=False).stdout.split()
    print(f"tango, python: {' '.join(env_note)}")
    for b in blocks:
        if b.kind is None:
            continue
        if b.skip:
            print(f"SKIP line {b.line} [{b.heading}] ({b.skip}): {_first_line(b)}")
            continue
        t0 = time.monotonic()
        res = run_block(b, folder, args.timeout)
        dt = time.monotonic() - t0
        if res.returncode != 0:
            print(f"FAIL line {b.line} [{b.heading}] after {dt:.1f} s, exit {res.returncode}:\n"
                  f"--- stdout ---\n{res.stdout[-3000:]}\n--- stderr ---\n{res.stderr[-3000:]}")
            return 1
        last = (res.stdout.strip().splitlines() or [""])[-1][:70]
        print(f"ok   line {b.line} [{b.heading}] {dt:.1f} s: {_first_line(b)}\n     -> {last}")
    print("all blocks ran" + ("" if args.keep else f"; removing {folder}"))
    if not args.keep:
        shutil.rmtree(folder, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
