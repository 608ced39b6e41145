#!/usr/bin/env bash
# 2026-12-24: the window build with T = 5,000 from the Intel runs of 2026-12-16 (the row every earlier window build
# used), beside the final build whose T = 5,000 is this machine's reruns (a build counts a config's newest run). Made
# from a consistent copy of the store in which today's T = 5,000 reruns (heuristic_sac_shaping__seed<s>, started after
# 2026-12-24 00:00 UTC) are marked KILLED, so the build counts the Intel ones; the store itself is not touched.
set -eu
store=${STORE:-/work/pin17/mlflow.db}
copy=/tmp/store_t5000_intel.db
py=/work/main/.venv/bin/python
cd /work/main
$py - "$store" "$copy" <<'PY'
import sqlite3, sys
src, dst = sys.argv[1:]
with sqlite3.connect(src) as a, sqlite3.connect(dst) as b:
    a.backup(b)
db = sqlite3.connect(dst)
n = db.execute("UPDATE runs SET status = 'KILLED' WHERE name LIKE 'heuristic_sac_shaping__seed%' "
               "AND start_time >= 1798070400000").rowcount  # 2026-12-24T00:00Z in ms
db.commit()
print(f"{n} of today's T = 5,000 reruns left out of the copy")
PY
$py -m prompted_explore.campaign.reproduce --profile paper --parts window --guides heuristic_sac_shaping \
    --build-only --tracking-uri sqlite:///$copy --out experiments/results/window/t5000_intel
