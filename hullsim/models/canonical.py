"""The canonical capsize equation in its general phase, eqs (36), (45), (46).

.. math::

    \\ddot x + \\beta \\dot x + x(1 - x)[1 + G\\cos(\\omega t + \\psi)] = F \\sin \\omega t

``psi = 0`` is the cos/sin equation (36); ``psi = 3*pi/2`` (270°) is the sin/sin
equation (46) (``cos(wt + 3pi/2) = sin wt``); any other ``psi`` is (45) with
``G = -b w^2/g`` and ``F = -a w^2``.  Time is the scaled time ``t = omega_n tau``
and ``x = theta/theta_v`` is measured from the tilted equilibrium, positive
towards the heeled side; escape over the hilltop (``x > 1``) is capsize.

The right-hand side is a plain numba function on floats (as poliastro's core):
the studies in :mod:`hullsim.dynamics` call it from their own compiled loops.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hullsim.models.base import Model, ModelRun, Start, described, outcome

#: Phase psi of the parametric term for each named equation.
EQ_PSI: dict[str, float] = {"36": 0.0, "46": 1.5 * math.pi}


def psi_for(eq: str, psi_deg: float | None = None) -> float:
    """Phase psi (radians) of the parametric term for ``--eq 36|46|45``.

    Parameters
    ----------
    eq
        ``"36"`` (cos/sin, psi = 0), ``"46"`` (sin/sin, psi = 270°) or ``"45"``
        (general phase, ``psi_deg`` required).
    psi_deg
        Phase in degrees for eq. (45).

    Returns
    -------
    float
        psi in radians.
    """
    from hullsim.errors import HullsimError

    if eq == "45":
        if psi_deg is None:
            raise HullsimError("--eq 45 needs --psi DEG")
        return math.radians(psi_deg)
    if eq not in EQ_PSI:
        raise HullsimError(f"unknown equation {eq!r}: choose 36, 46 or 45")
    if psi_deg is not None:
        raise HullsimError(f"--psi applies to --eq 45 only, not {eq}")
    return EQ_PSI[eq]


@nb.njit(cache=True, fastmath=False)
def accel(
    x: float, v: float, t: float, beta: float, omega: float, F: float, G: float, psi: float
) -> float:
    """Acceleration x'' of eq. (45) at state (x, v = x') and scaled time t."""
    return (
        F * math.sin(omega * t) - beta * v - x * (1.0 - x) * (1.0 + G * math.cos(omega * t + psi))
    )


def rhs(
    t: float, y: np.ndarray, beta: float, omega: float, F: float, G: float, psi: float
) -> np.ndarray:
    """First-order form of eq. (45) for :func:`scipy.integrate.solve_ivp`."""
    x, v = y
    return np.array(
        [
            v,
            F * math.sin(omega * t)
            - beta * v
            - x * (1.0 - x) * (1.0 + G * math.cos(omega * t + psi)),
        ]
    )


@nb.njit(cache=True)
def rk4(
    x0: float,
    v0: float,
    t0: float,
    dt: float,
    nsteps: int,
    beta: float,
    omega: float,
    F: float,
    G: float,
    psi: float,
) -> np.ndarray:
    """Classical RK4 trajectory of eq. (45); returns an (nsteps + 1, 2) array of (x, x')."""
    out = np.empty((nsteps + 1, 2))
    x, v, t = x0, v0, t0
    out[0, 0], out[0, 1] = x, v
    for i in range(nsteps):
        k1x, k1v = v, accel(x, v, t, beta, omega, F, G, psi)
        k2x, k2v = (
            v + 0.5 * dt * k1v,
            accel(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v, t + 0.5 * dt, beta, omega, F, G, psi),
        )
        k3x, k3v = (
            v + 0.5 * dt * k2v,
            accel(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v, t + 0.5 * dt, beta, omega, F, G, psi),
        )
        k4x, k4v = v + dt * k3v, accel(x + dt * k3x, v + dt * k3v, t + dt, beta, omega, F, G, psi)
        x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x)
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
        t += dt
        out[i + 1, 0], out[i + 1, 1] = x, v
    return out


# ----------------------------------------------------------------- registry entry


class CanonicalModel(Model):
    """The hull's canonical equation as an entry of :data:`hullsim.models.MODELS`.

    Eq. (36) (biased hull) or its symmetric form x'' + beta x' + x(1 - x^2)[...] (unbiased
    hull) with the parameters of :func:`hullsim.models.mapping.canonical_parameters`
    (``setup.canonical``), integrated in the scaled time t = omega_n tau and mapped back
    to the relative roll in degrees and to seconds.
    """

    name = "canonical"
    description = "canonical capsize equation (36) of the hull's mapping (33)-(35), roll only"
    columns = {
        **described("t_s", "roll_deg", "abs_roll_deg"),
        "x": "1: canonical roll x = theta/theta_v from the tilted equilibrium, towards the "
        "heeled side (eq. 36)",
        "x_dot": "1: dx/dt in the scaled time t = omega_n tau",
        **described("roll_rate_deg_s", "gz_m", "ge_m_s2"),
    }
    heave_sway = False
    per_station = False
    basin = False
    notes = ("heave and sway are not modelled (static balance)",)

    def unavailable(self, setup) -> str | None:
        """The mapping's reason where the hull has no canonical form (``setup.canonical``)."""
        if setup.canonical is None:
            return setup.canonical_note or "not available"
        return None

    def run(self, setup, start: Start, duration: float, dt: float, progress=None) -> ModelRun:
        """Integrate eq. (36) (or the symmetric form) and map x back to the relative roll.

        The forcing is the wave's at the point where the reduced and coupled models take
        it, midship (``wave_x``, 0): its time origin is t0 = wave_phase / omega (the crest
        at midship), the pulse's taper is the one midship sees (it starts there at
        tau = k cos(mu) wave_x / omega_f), and phi is taken there too.
        """
        from hullsim.errors import HullsimError
        from hullsim.models.simulate import canonical_general_rk4
        from hullsim.waves import pulse_envelope

        s = setup
        c = s.canonical
        if c is None:
            raise HullsimError(f"canonical model: {s.canonical_note}")
        wn = c.omega_n
        x0 = float(c.x_of_theta(start.roll))
        nsteps = int(round(duration / dt))
        sym = c.form == "symmetric"
        # capsize limits on the relative roll, in x
        xa = float(c.x_of_theta(s.theta_hi))
        xb = float(c.x_of_theta(s.theta_lo))
        x_lo, x_hi = min(xa, xb), max(xa, xb)
        w = s.wave
        ncyc = w.pulse_cycles if w.kind == "pulse" else 0.0
        chi0 = c.wave_phase
        # the taper's cycle count at midship, (omega_f tau - (chi0 - eps)) / 2 pi, at tau = 0
        eps = float(w.eps[0]) if len(w.eps) else 0.0
        cyc0 = -(chi0 - eps) / (2 * math.pi)
        out, status = canonical_general_rk4(
            x0,
            0.0,
            dt * wn,
            nsteps,
            c.beta,
            c.omega,
            c.F,
            c.G,
            c.psi,
            sym,
            ncyc,
            w.ramp_cycles,
            x_lo,
            x_hi,
            chi0,
            cyc0,
        )
        if progress is not None:
            progress(len(out) - 1)
        t = np.arange(len(out)) * dt
        th = c.theta_of_x(out[:, 0])
        phi = (
            np.array([w.roll_field(c.wave_x, 0.0, ti)[0, 0] for ti in t])
            if not w.is_calm
            else 0 * t
        )
        r = out[:, 0] * (1 - out[:, 0] ** 2) if sym else out[:, 0] * (1 - out[:, 0])
        h = s.hull
        gz = c.side * s.restoring.c * c.theta_v * r / (h.mass * h.g)
        env = np.ones_like(t)
        if ncyc > 0:
            cyc = c.omega * wn * t / (2 * math.pi) + cyc0
            env = np.array([pulse_envelope(n, ncyc, w.ramp_cycles)[0] for n in cyc])
        ge = h.g * (1 + env * c.G * np.cos(c.omega * wn * t - chi0 + c.psi))
        cols = {
            "t_s": t,
            "roll_deg": np.degrees(th),
            "abs_roll_deg": np.degrees(th + phi),
            "x": out[:, 0],
            "x_dot": out[:, 1],
            "roll_rate_deg_s": np.degrees(c.side * c.theta_v * wn * out[:, 1]),
            "gz_m": gz,
            "ge_m_s2": ge,
        }
        last = {"roll": out[-1, 0], "roll rate": out[-1, 1]}
        cap, tc = outcome(self.name, status, float(t[-1]), s, dt, last)
        return ModelRun(self.name, cols, cap, tc, notes=list(self.notes))


#: The registry's ``canonical`` model.
MODEL = CanonicalModel()
