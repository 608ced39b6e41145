"""PyBullet simulator wrapper: one physics client, fixed physics settings, counted steps.

Keeping the client, the physics parameters and the step counter in one place means every other module
(robot, scene, primitives) talks to the same world, and every timeout in the project is counted in
simulation steps rather than wall-clock time.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import pybullet as p
import pybullet_data

TABLE_THICKNESS = 0.04


@dataclass(frozen=True)
class SimConfig:
    """Physics settings. 10 solver iterations run ~3x faster than PyBullet's 50 and grasp just as well here."""

    time_step: float
    solver_iterations: int
    gravity: float
    gui: bool
    # Table top rectangle (world frame, metres). The robot base stands at the origin.
    table_x: tuple[float, float]
    table_y: tuple[float, float]


class Simulator:
    """Owns a PyBullet client: the table, stepping, and the world reset used by the env."""

    def __init__(self, config: SimConfig) -> None:
        self.config = config
        if self.config.gui and not os.environ.get("DISPLAY"):
            raise RuntimeError(
                "render_mode='human' opens the PyBullet GUI and needs a display (DISPLAY is unset); "
                "use render_mode='rgb_array' on a headless machine"
            )
        mode = p.GUI if self.config.gui else p.DIRECT
        self.client = p.connect(mode)
        if self.client < 0:
            raise RuntimeError("could not connect to PyBullet (a GUI needs a display)")
        self.steps = 0  # simulation steps since construction: the only clock the project uses
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self.client)
        self._configure()
        self.table_id = self._make_table()

    # -- setup ---------------------------------------------------------------------------------
    def _configure(self) -> None:
        c = self.config
        p.setGravity(0, 0, c.gravity, physicsClientId=self.client)
        p.setTimeStep(c.time_step, physicsClientId=self.client)
        # deterministicOverlappingPairs sorts broad-phase pairs, so the solver order (and thus the
        # result) does not depend on the world's history of added/removed bodies.
        p.setPhysicsEngineParameter(
            numSolverIterations=c.solver_iterations,
            deterministicOverlappingPairs=1,
            physicsClientId=self.client,
        )
        if c.gui:
            p.configureDebugVisualizer(p.COV_ENABLE_GUI, 0, physicsClientId=self.client)

    def _make_table(self) -> int:
        c = self.config
        half = [
            (c.table_x[1] - c.table_x[0]) / 2,
            (c.table_y[1] - c.table_y[0]) / 2,
            TABLE_THICKNESS / 2,
        ]
        centre = [(c.table_x[0] + c.table_x[1]) / 2, (c.table_y[0] + c.table_y[1]) / 2, -half[2]]
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self.client)
        vis = p.createVisualShape(
            p.GEOM_BOX, halfExtents=half, rgbaColor=[0.82, 0.71, 0.55, 1], physicsClientId=self.client
        )
        body = p.createMultiBody(0, col, vis, centre, physicsClientId=self.client)
        p.changeDynamics(body, -1, lateralFriction=0.6, physicsClientId=self.client)
        return body

    # -- running -------------------------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        """Advance the physics by ``n`` fixed steps."""
        for _ in range(n):
            p.stepSimulation(physicsClientId=self.client)
        self.steps += n

    def save_state(self) -> int:
        return p.saveState(physicsClientId=self.client)

    def restore_state(self, state_id: int) -> None:
        p.restoreState(stateId=state_id, physicsClientId=self.client)

    def remove_body(self, body_id: int) -> None:
        p.removeBody(body_id, physicsClientId=self.client)

    def close(self) -> None:
        if self.client >= 0 and p.isConnected(self.client):
            p.disconnect(self.client)
        self.client = -1
