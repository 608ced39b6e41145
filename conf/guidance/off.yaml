# No guidance: the window is closed (t_guide 0), the proposer is never called. eps0 and schedule are
# window.yaml's, inherited (unused).
defaults:
  - window
  - _self_
name: "off"
t_guide: 0
