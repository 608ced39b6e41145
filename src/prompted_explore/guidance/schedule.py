"""epsilon_t schedules over the guidance window: epsilon_0 at step 0, exactly 0 from T_guide on."""

from __future__ import annotations

import math
from dataclasses import dataclass

SCHEDULES = ("linear", "exponential", "step", "constant")


@dataclass(frozen=True)
class EpsilonSchedule:
    """``linear`` (the paper's, conf/guidance/window.yaml) falls from eps0 to 0 at t_guide; ``exponential``
    decays with ``decay_to`` of eps0 left at t_guide (then drops to 0); ``step`` holds eps0 then halves it
    at each of ``steps`` equal stages; ``constant`` holds eps0. All are 0 for t >= t_guide.

    The one spec of the guidance group (its Hydra schema is these fields plus ``name``, run.config_schema):
    no defaults, the values live in conf/guidance/."""

    t_guide: int
    eps0: float
    schedule: str  # one of SCHEDULES
    decay_to: float  # exponential only
    steps: int  # step only

    def __post_init__(self) -> None:
        if self.t_guide < 0:
            raise ValueError(f"t_guide must be >= 0, got {self.t_guide}")
        if not 0.0 <= self.eps0 <= 1.0:
            raise ValueError(f"eps0 must lie in [0, 1], got {self.eps0}")
        if self.schedule not in SCHEDULES:
            raise ValueError(f"guidance.schedule must be one of {SCHEDULES}, got {self.schedule!r}")
        if self.schedule == "exponential" and not 0.0 < self.decay_to < 1.0:
            raise ValueError("decay_to must lie in (0, 1)")
        if self.schedule == "step" and self.steps < 1:
            raise ValueError("steps must be >= 1")

    def __call__(self, t: int) -> float:
        if t < 0:
            raise ValueError(f"step must be >= 0, got {t}")
        if t >= self.t_guide:
            return 0.0
        frac = t / self.t_guide
        if self.schedule == "linear":
            return self.eps0 * (1.0 - frac)
        if self.schedule == "exponential":
            return self.eps0 * math.exp(math.log(self.decay_to) * frac)
        if self.schedule == "step":
            return self.eps0 * 0.5 ** math.floor(frac * self.steps)
        return self.eps0
