"""Planar geometry of block footprints (oriented rectangles on the table)."""

from __future__ import annotations

import math

import numpy as np


def rect_corners(cx: float, cy: float, hx: float, hy: float, yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    rot = np.array([[c, -s], [s, c]])
    return local @ rot.T + np.array([cx, cy])


def rects_overlap(a: np.ndarray, b: np.ndarray, tol: float = 0.0) -> bool:
    """Separating-axis test for two convex quadrilaterals given by corners; ``tol`` > 0 shrinks."""
    for poly in (a, b):
        for i in range(4):
            edge = poly[(i + 1) % 4] - poly[i]
            axis = np.array([-edge[1], edge[0]])
            n = np.linalg.norm(axis)
            if n == 0:
                continue
            axis /= n
            pa, pb = a @ axis, b @ axis
            if pa.max() <= pb.min() + tol or pb.max() <= pa.min() + tol:
                return False
    return True


def to_frame(points: np.ndarray, cx: float, cy: float, yaw: float) -> np.ndarray:
    """Express world points in the frame of a rectangle centred at (cx, cy) rotated by yaw."""
    c, s = math.cos(yaw), math.sin(yaw)
    d = points - np.array([cx, cy])
    return np.stack([d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c], axis=1)


def wrap_angle(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def wrap_half(a: float) -> float:
    """Wrap to [-pi/2, pi/2): for symmetric things such as a parallel jaw's closing axis."""
    return (a + math.pi / 2) % math.pi - math.pi / 2
