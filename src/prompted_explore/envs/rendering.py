"""Headless rendering (TinyRenderer) and episode recording to GIF/MP4."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pybullet as p

CAMERA_TARGET = (0.65, 0.0, 0.0)


def render_rgb(client: int, width: int = 320, height: int = 240) -> np.ndarray:
    """An RGB frame (H, W, 3) of the workspace from a fixed oblique camera, no display needed."""
    view = p.computeViewMatrixFromYawPitchRoll(CAMERA_TARGET, 0.85, 60, -40, 0, 2, physicsClientId=client)
    proj = p.computeProjectionMatrixFOV(50, width / height, 0.05, 5.0, physicsClientId=client)
    _, _, rgba, _, _ = p.getCameraImage(
        width, height, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=client
    )
    return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]


def write_video(frames: list[np.ndarray], path: str | Path, fps: int = 2) -> Path:
    """Write frames to ``.gif`` (Pillow) or ``.mp4`` (imageio-ffmpeg), chosen by the suffix."""
    import imageio.v2 as imageio

    path = Path(path)
    if not frames:
        raise ValueError("no frames to write")
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".gif":
        imageio.mimsave(path, frames, duration=1000 / fps, loop=0)
    elif path.suffix == ".mp4":
        imageio.mimsave(path, frames, fps=fps, macro_block_size=1)
    else:
        raise ValueError(f"unsupported video format '{path.suffix}' (use .gif or .mp4)")
    return path


def record_episode(env, policy: Callable[[np.ndarray, dict], np.ndarray], path: str | Path, seed: int = 0, fps: int = 2, options: dict | None = None) -> dict:
    """Run one episode of ``env`` (render_mode='rgb_array') with ``policy(obs, info)`` and save it."""
    obs, info = env.reset(seed=seed, options=options)
    frames = [env.render()]
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs, info))
        frames.append(env.render())
        total += reward
        steps += 1
        if terminated or truncated:
            break
    write_video(frames, path, fps)
    return {"return": total, "steps": steps, "success": bool(info["success"]), "path": str(path)}
