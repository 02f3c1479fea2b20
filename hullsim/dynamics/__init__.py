"""Nonlinear-dynamics studies of the canonical and reduced models (paper §3)."""
