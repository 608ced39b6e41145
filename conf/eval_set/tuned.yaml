# The evaluation set every calibration and Table I so far used: seeded episodes from seed_offset
# (+ 10,000 x training seed + episode) and the 36 shipped scene files (experiments/make_scenes.py --seed 2026).
# Not part of a run's config hash (run_identity.identity drops it), so runs made before this group existed keep theirs.
name: tuned
seed_offset: 1000003
scenes: experiments/scenes
