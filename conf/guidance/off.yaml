name: off
t_guide: 0
