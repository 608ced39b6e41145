#!/usr/bin/env bash
# Build the attribution folder from the pinned store and print every number the README needs.
cd /work/main
.venv/bin/python -m prompted_explore.campaign.reproduce --profile paper --parts table ablation \
  --tracking-uri sqlite:////work/pin17/mlflow.db --build-only --out experiments/results/attribution 2>&1 | grep -v Warn > /tmp/attr_summary.txt
.venv/bin/python -m prompted_explore.analysis.stats --runs-csv experiments/results/attribution/runs.csv --out experiments/results/attribution \
  --pairs llm_sac_shaping:heuristic_sac_shaping llm_sac_shaping:sac_shaping heuristic_sac_shaping:sac_shaping random_sac_shaping:sac_shaping heuristic_sac_shaping:random_sac_shaping 2>&1 | grep -v Warn
.venv/bin/python - <<'PY'
import pandas as pd, sqlite3
r=pd.read_csv('experiments/results/attribution/runs.csv')
r["wall_s"]=(pd.to_datetime(r.end_time)-pd.to_datetime(r.start_time)).dt.total_seconds()
for m,g in r.groupby('tags.method'):
    g=g.sort_values('tags.seed')
    print(m, 'n', len(g), 'mean %.1f'%(100*g['metrics.final/success_rate'].mean()), 'high %.1f'%(100*g['metrics.final/success_rate/high'].mean()))
    for _,x in g.iterrows():
        print('   seed', x['tags.seed'], '%.1f'%(100*x['metrics.final/success_rate']), 'high %.1f'%(100*x['metrics.final/success_rate/high']),
              'sust', x['curve/sustained_steps_to/0.7'], 'first', x['metrics.time_to_success/0.7'], 'auc %.3f'%x['curve/auc'], 'wall %.0f'%x['wall_s'], x['start_time'][:19])
PY
