# The paper's stack (Zang et al. 2022, the winning code's numbers): RaceConfig's defaults, every
# key as docs/config.md lists it. `race --preset paper` (the default) reads this file.
name: paper
