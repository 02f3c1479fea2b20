"""Behaviour pinned while the modules were typed (mypy's findings)."""

from __future__ import annotations

import pytest

from hullsim import limits


def test_range_ends_for_arithmetic() -> None:
    """``low_end``/``high_end`` are the ends of a bounded range, and an unbounded side is a
    programming error (a ValueError), never None reaching arithmetic."""
    rng = limits.DISPLACEMENT_FRACTION
    assert rng.low is not None and rng.low_end == rng.low
    half = limits.Range("test quantity", 0.0, None, "m", "a test", open_low=True)
    assert half.low_end == 0.0
    with pytest.raises(ValueError, match="test quantity"):
        _ = half.high_end


def test_grid_sides() -> None:
    """A basin grid is one count or two: (nx, nv) is read as given, a count for both sides,
    and three counts is a HullsimError naming the grid (it was an unpacking ValueError)."""
    from hullsim.dynamics.basins import grid_axes, grid_sides
    from hullsim.errors import HullsimError

    assert grid_sides(7) == (7, 7)
    assert grid_sides((3, 5)) == (3, 5)
    xs, vs = grid_axes((4, 2), (0.0, 1.0, -1.0, 1.0))
    assert xs.tolist() == [0.125, 0.375, 0.625, 0.875] and vs.tolist() == [-0.5, 0.5]
    with pytest.raises(HullsimError, match="--grid must be one count or two"):
        grid_sides((3, 4, 5), "--grid")


def test_switch_at_flip_needs_a_flip() -> None:
    """Branch switching starts along a flip's eigenvector: a fold, or a flip without its
    eigenvector, is refused by name (it was a TypeError on ``None[0]``)."""
    import numpy as np

    from hullsim.dynamics import orbits as o
    from hullsim.errors import HullsimError

    sys, line = o.System.canonical(0.1, 0.85, 0.0, 100), o.Line.ray(0.0)
    mu = np.array([-1.0, 0.5])
    for special in (
        o.Special(0.1, 0.1, 0.0, 0.0, 0.0, mu, kind="fold", eigvec=np.array([1.0, 0.0])),
        o.Special(0.1, 0.1, 0.0, 0.0, 0.0, mu, kind="flip"),
    ):
        with pytest.raises(HullsimError, match="switch_at_flip needs a flip"):
            o.switch_at_flip(sys, line, special)
