#!/usr/bin/env bash
# 2026-12-18: the LLM runs took ~75 min each on this AMD machine beside a test suite (not ~45), so seeds 2-3 could
# not finish in the session; placeholder final_eval.csv files made the 07:29 queues skip llm_sac_shaping /
# llm_sac_ppo_gate seeds 2-3, and each lane went on with window runs (issue 25.4) at a newer commit (worktree /work/wt2,
# which tags runtime.numeric_domain). Usage, per lane: then_window_2026-12-18.sh <queue pid> "method:seed:t_guide ..."
while kill -0 "$1" 2>/dev/null; do sleep 20; done
cd /work/main && WT=/work/wt2 bash experiments/scripts/table_llm_rerun/queue_2026-12-18.sh "$2"
