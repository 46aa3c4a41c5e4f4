"""Robot descriptions (kb/robots/*.yaml): arms on fixed bases, or on a mobile platform."""

from __future__ import annotations

import pytest

from kb.scene import Platform, SceneError, load_robot


def test_albert_stands_on_a_platform_and_dual_panda_on_fixed_bases():
    albert = load_robot("albert")
    assert albert.hands == ("right",)
    assert albert.platform == Platform(rail=(-0.6, 0.6), speed=0.3, standoff=0.55,
                                       head=((0.45, -0.30, 1.40), (0.0, 0.50, 0.0)))
    assert load_robot("dual-panda").platform is None
    assert albert.with_hands(1).platform == albert.platform


@pytest.mark.parametrize(("platform", "error"), [
    ("[1, 2]", "platform: expected a mapping"),
    ("{rail: [0.5, -0.5]}", "platform.rail: expected [x_min, x_max]"),
    ("{rail: [-0.5]}", "platform.rail: expected [x_min, x_max]"),
    ("{rail: [-0.5, 0.5], speed: 0}", "platform.speed: expected a positive number (m/s); got 0"),
    ("{rail: [-0.5, 0.5], standoff: fast}", "platform.standoff: expected a positive number (metres)"),
    ("{rail: [-0.5, 0.5], wheels: 4}", "platform.wheels: unknown key"),
    ("{rail: [-0.5, 0.5], head: [0, 0, 1]}", "platform.head: expected {eye: [x, y, z], target: [x, y, z]}"),
    ("{rail: [-0.5, 0.5], head: {eye: [0, 0, 1]}}", "platform.head: expected {eye"),
    ("{rail: [-0.5, 0.5], head: {eye: [0, 0], target: [0, 0.5, 0]}}", "platform.head.eye: expected [x, y, z]"),
    ("{rail: [-0.5, 0.5], head: {eye: [0, 0, 1], target: [0, up, 0]}}", "platform.head.target: expected [x, y, z]"),
])
def test_a_bad_platform_is_reported_with_file_and_key(tmp_path, platform, error):
    path = tmp_path / "rover.yaml"
    path.write_text("name: rover\narms:\n  right: {base: [0.4, -0.1, 0.0]}\n"
                    f"platform: {platform}\n", encoding="utf-8")
    with pytest.raises(SceneError) as exc:
        load_robot(path)
    assert str(path) in str(exc.value) and error in str(exc.value)
