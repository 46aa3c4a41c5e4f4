"""Frames of a scene camera while the simulation runs, written as a GIF (``sous run --video``).

The camera stands behind the table, facing the robot, so that the arms, a mobile platform and the
places are all in view.  Used by plan runs (:mod:`executor.run`) and program runs
(:mod:`executor.program_sim`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

__all__ = ["Video"]


@dataclass
class Video:
    """One frame every ``every`` simulated seconds: call it with the world after each physics step."""

    every: float = 0.25
    frames: list[Any] = field(default_factory=list)
    _next: float = 0.0

    def __call__(self, world: Any) -> None:
        if world.time >= self._next:
            self.frame(world)
            self._next += self.every

    def frame(self, world: Any) -> None:
        from executor.perception import Camera, render

        cam = Camera("scene", (0.0, 1.25, 0.95), (0.0, 0.3, 0.1), fov=60.0, width=320, height=240)
        rgb, _, _ = render(world, cam)
        self.frames.append(rgb.copy())

    def write(self, path: str) -> str:
        """Write the frames as an animated GIF at their real pace; an empty video is one black frame."""
        from PIL import Image

        images = [Image.fromarray(f) for f in self.frames] or [Image.new("RGB", (320, 240))]
        images[0].save(path, save_all=True, append_images=images[1:], duration=int(self.every * 1000), loop=0)
        return path
