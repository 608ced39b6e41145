# How every results folder built from training runs is rebuilt from its committed run records (make tables).
#
# Each folder: `records`, the manifest naming its runs (their records are in records/), and `steps`, the commands
# that write its tables and figures, in order. A step is a module of the package and its arguments, run as
# `python -m prompted_explore.<module> ...`. Placeholders: {out} the folder's output (DIR/<folder>), {records} its
# manifest, {built} DIR (a step may read a folder built before it), {results} this folder (committed inputs that
# are not training runs: the reference policies' evaluations). Nothing is launched; a store is never read.
table1:
  records: table1/records.txt
  steps:
    - campaign.reproduce --profile paper --parts table ablation --llm-build any --records {records} --out {out}
    - >-
      analysis.stats --runs-csv {out}/runs.csv --out {out} --pairs llm_sac_shaping:sac_shaping
      llm_sac_shaping:llm_sac_sparse llm_sac_sparse:sac_sparse llm_sac_ppo_gate:llm_sac_shaping
      llm_sac_shaping:heuristic_sac_shaping heuristic_sac_shaping:sac_shaping geometry_sac_shaping:sac_shaping
      llm_sac_shaping:geometry_sac_shaping
attribution:
  records: attribution/records.txt
  steps:
    - campaign.reproduce --profile paper --parts table ablation --llm-build any --records {records} --out {out}
    - >-
      analysis.stats --runs-csv {out}/runs.csv --out {out} --pairs llm_sac_shaping:heuristic_sac_shaping
      llm_sac_shaping:sac_shaping heuristic_sac_shaping:sac_shaping random_sac_shaping:sac_shaping
      heuristic_sac_shaping:random_sac_shaping
confirmation:
  records: confirmation/records.txt
  steps:
    - >-
      campaign.reproduce --profile paper --seeds 5 6 7 8 9 --parts table ablation --llm-build any
      --reference-runs {results}/confirmation/reference_policies/reference_runs.csv --records {records} --out {out}
      eval_set=heldout
    - analysis.seed_spread --runs-csv {out}/runs.csv --out {out}
    - >-
      analysis.stats --runs-csv {out}/runs.csv --out {out} --pairs llm_sac_shaping:sac_shaping
      llm_sac_shaping:heuristic_sac_shaping heuristic_sac_shaping:sac_shaping llm_sac_ppo_gate:sac_shaping
      --family llm_sac_shaping:sac_shaping llm_sac_shaping:heuristic_sac_shaping --claimed llm_sac_shaping:sac_shaping
window:
  records: window/records.txt
  steps:
    - >-
      campaign.reproduce --profile paper --parts window --guides heuristic_sac_shaping --llm-build any
      --records {records} --out {out}
    - >-
      analysis.window_vs_policy --runs {out}/runs.csv --reference {results}/reference_policies/reference_runs.csv
      --out {out}/vs_heuristic_policy.md
window/t5000_intel:
  records: window/t5000_intel/records.txt
  steps:
    - >-
      campaign.reproduce --profile paper --parts window --guides heuristic_sac_shaping --llm-build any
      --records {records} --out {out}
    - >-
      analysis.window_vs_policy --runs {out}/runs.csv --reference {results}/reference_policies/reference_runs.csv
      --out {out}/vs_heuristic_policy.md
window_llm:
  records: window_llm/records.txt
  steps:
    - >-
      campaign.reproduce --profile paper --parts window --guides llm_sac_shaping --llm-build any
      --records {records} --out {out}
    - analysis.window_guides --runs {built}/window/runs.csv {out}/runs.csv --out {out}
    - >-
      analysis.window_vs_policy --runs {out}/runs.csv --reference {results}/reference_policies/reference_runs.csv
      --out {out}/vs_heuristic_policy.md
numeric_domain:
  records: numeric_domain/records.txt
  steps:
    - campaign.reproduce --profile paper --parts table --llm-build any --records {records} --out {out}
    - analysis.domain_effect --runs-csv {built}/attribution/runs.csv {out}/runs.csv --methods sac_shaping --out {out}
    - >-
      analysis.stats --runs-csv {out}/runs.csv --out {out} --pairs llm_sac_shaping:sac_shaping
      llm_sac_ppo_gate:sac_shaping
guide_quality/curve:
  records: guide_quality/curve/records.txt
  steps:
    - campaign.reproduce --profile paper --parts guide_quality --llm-build any --records {records} --out {out}
