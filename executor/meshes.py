"""Generated meshes for the simulated props (OBJ files): what primitives cannot shape.

Seed 000, 4.1: pybullet_data has no kitchen props; the halves of a cut food are half ellipsoids and a
marker is a textured square (:mod:`executor.world` builds the bodies).
"""

from __future__ import annotations

import math
from pathlib import Path

__all__ = ["write_ellipsoid_obj", "write_quad_obj"]


def write_ellipsoid_obj(
    path: Path, axes: tuple[float, float, float], half: str = "", n_lat: int = 8, n_lon: int = 14
) -> Path:
    """A (half) ellipsoid as an OBJ mesh centred at the origin; ``half`` is '', '+x' or '-x'.

    A half may name the cut plane's offset along x after the sign (``'+x0.004'``: the part with
    x >= 0.004), for a cut that is not through the centre.
    """
    ax, ay, az = axes
    cut = float(half[2:]) if len(half) > 2 else 0.0
    half = half[:2]
    verts: list[tuple[float, float, float]] = []
    for i in range(n_lat + 1):
        theta = math.pi * i / n_lat
        for j in range(n_lon):
            phi = 2 * math.pi * j / n_lon
            x = ax * math.sin(theta) * math.cos(phi)
            y = ay * math.sin(theta) * math.sin(phi)
            z = az * math.cos(theta)
            if half == "+x":
                x = max(x, cut)
            elif half == "-x":
                x = min(x, cut)
            verts.append((x, y, z))
    faces = []
    for i in range(n_lat):
        for j in range(n_lon):
            a = i * n_lon + j
            b = i * n_lon + (j + 1) % n_lon
            c = (i + 1) * n_lon + j
            d = (i + 1) * n_lon + (j + 1) % n_lon
            faces.append((a, c, d))
            faces.append((a, d, b))
    lines = [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in verts]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    path.write_text("\n".join(lines) + "\n")
    return path


def write_quad_obj(path: Path) -> Path:
    """A unit square in the xy plane facing +z, with texture coordinates (for a marker image)."""
    path.write_text(
        "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
        "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
    )
    return path
