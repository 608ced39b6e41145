# The held-out evaluation set of the pre-registered confirmation (experiments/protocols/confirm.md): its own
# seeded range and its own scene files (experiments/make_scenes.py --seed 77031 --out experiments/scenes_heldout),
# used by no calibration. Part of the config hash: a held-out run is never mistaken for a tuned-set run.
name: heldout
seed_offset: 5000011
scenes: experiments/scenes_heldout
