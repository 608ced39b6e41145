#!/bin/bash
# side by side: pre-refactor (9a6210a) vs refactored main, alternating, same niceness
for i in 1 2 3   # rounds 4-6: same with "for tree in main old9a" (new first); do
  for tree in old9a main; do
    echo "== round $i $tree $(date +%T)"
    (cd /work/$tree && PYTHONPATH=/work/$tree/src nice -n 5 /work/main/.venv/bin/python experiments/bench_train.py --steps 300 --repeats 1 --settings off heuristic --json 2>/dev/null | tail -1)
  done
done
