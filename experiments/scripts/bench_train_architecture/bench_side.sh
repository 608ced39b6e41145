#!/bin/bash
# Side by side: the training loop before the issue-27 refactors (OLD tree) and after (NEW tree),
# alternating which tree goes first each round, same niceness, nothing else running.
#   bash experiments/scripts/bench_train_architecture/bench_side.sh /work/old7de /work/new0def 8 > rounds.log
# (trees: git worktree add /work/old7de 7de87e9; git worktree add /work/new0def 0def6ee)
old=$1 new=$2 rounds=${3:-8}
py=/work/main/.venv/bin/python
for i in $(seq 1 "$rounds"); do
  if (( i % 2 )); then order="$old $new"; else order="$new $old"; fi
  for tree in $order; do
    echo "== round $i $(basename "$tree") $(git -C "$tree" rev-parse --short HEAD) $(date -u +%T)"
    (cd "$tree" && PYTHONPATH="$tree/src" nice -n 5 "$py" experiments/bench_train.py --steps 300 --repeats 1 --settings off heuristic --json 2>/dev/null | tail -1)
  done
done
