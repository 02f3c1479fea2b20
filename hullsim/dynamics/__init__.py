"""Nonlinear-dynamics studies of the canonical and reduced models (paper §3).

The constants below belong to :mod:`hullsim.dynamics.bifurcation` (which re-exports them);
they are declared here, in a module that imports nothing, because the command line
reads them for its help, and importing the studies imports numba (as
:data:`hullsim.models.MODELS` and :data:`hullsim.models.DEFAULT` keep the models' names
for the same reason).
"""

#: Fewest period-doubling flips (C included) from which the Feigenbaum ratios are
#: reported as converged: along G = 5 F of eq. (36) the ratios of 6 flips are 6.48, 5.06,
#: 4.674, 4.666, so the third (from 5 flips) is the first within 0.2 % of 4.6692.
FEIGENBAUM_MIN_LEVELS = 5

#: The restorings of :func:`hullsim.dynamics.bifurcation.hull_bifurcation`: what its JSON
#: ``model`` says.
HULL_RESTORINGS = {
    "tabulated": "reduced roll model: tabulated biased G_z, quadratic damping (as basin HULL)",
    "quadratic": "quadratic fit (32): eq. (36), linear damping",
}
