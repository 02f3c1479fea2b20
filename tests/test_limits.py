"""hullsim.limits: the ends of a range as numbers for arithmetic."""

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
