# No gate: the method is plain (guided) SAC. The gate's terms are ppo.yaml's, inherited so that every
# run's resolved config carries them once (they are part of the config hash), but unused.
defaults:
  - ppo
  - _self_
name: none
enabled: false
