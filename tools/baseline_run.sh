#!/usr/bin/env bash
# Before/after run of a refactor: maps, bench query, bench plan and the CLI batch on fixed seeds.
# Usage: tools/baseline_run.sh OUTDIR [PAIRS_DIR]
#   OUTDIR gets planar3.tmap / panda4.tmap (--seed 0), query_<robot>.json, plan_<robot>.json and
#   batch_<robot>.jsonl (tango plan MAP --queries pairs_<robot>.jsonl). The pair files are taken
#   from PAIRS_DIR when given (so that both runs answer the same queries), else drawn here.
# Compare two runs with: python tools/compare_runs.py BEFORE AFTER
set -euo pipefail
out=$1
pairs=${2:-$out}
here=$(cd "$(dirname "$0")/.." && pwd)
py=${PYTHON:-$here/.venv/bin/python}
tango() { "$py" -c "from tango_planner.cli import entry; entry()" "$@"; }
mkdir -p "$out"
for r in planar3 panda4; do
  tango build "$r" -o "$out/$r.tmap" --seed 0 --quiet --force
  if [ ! -f "$pairs/pairs_$r.jsonl" ]; then
    "$py" - "$out/$r.tmap" "$pairs/pairs_$r.jsonl" <<'PY'
import json, sys
from tango_planner.mapping import load_map
from tango_planner.studies.pairs import random_pairs
m = load_map(sys.argv[1])
with open(sys.argv[2], "w") as fh:
    for i, (s, g) in enumerate(random_pairs(m.safe_set, 20, 7)):
        fh.write(json.dumps({"id": i, "start": s.tolist(), "goal": g.tolist()}) + "\n")
PY
  fi
  tango bench query "$out/$r.tmap" --pairs 100 --json > "$out/query_$r.json"
  tango bench plan "$out/$r.tmap" --pairs 30 --planners tango --json --quiet > "$out/plan_$r.json"
  tango plan "$out/$r.tmap" --queries "$pairs/pairs_$r.jsonl" > "$out/batch_$r.jsonl" || true
done
