"""The compiled kernels of hullsim: plain numba functions on floats and arrays.

No objects and no units, in the manner of poliastro's ``core``: the classes and
functions above (:mod:`hullsim.hydrostatics`, :mod:`hullsim.waves`,
:mod:`hullsim.models`, :mod:`hullsim.dynamics`) check the inputs, build the arrays
and call these.  Each equation is written once, here.  Nothing in ``core`` imports
anything of hullsim outside ``core`` (not even :mod:`hullsim.errors`): a kernel that
can fail returns a status code, and the layer above raises.

Modules
-------
clip
    The half-plane clip of hull sections, static balance and the GZ curve.
waves
    Surface-wave kinematics, particle displacement and labels, the pulse taper, and
    the angle phi and magnitude of the effective gravity g_e.
table
    A function tabulated as a piecewise cubic on a uniform grid (G_z, v_s, the
    restoring R(x)): one coefficient layout, one evaluation and its slope.
canonical
    The roll equation (45): its one right-hand side with the restoring and damping
    variants, the pulse-tapered forcing, the variational form, the RK4 steps and the
    trajectory loop.
orbits
    The loops of the periodic-orbit studies: the period map with its monodromy matrix
    and sensitivity, one forcing period, stroboscopic sweeps and clouds of starts.
mathieu
    The Ince-Strutt chart of the tilted equilibrium.
basins
    The safe-basin kernel: many starts of eq. (45) at once, threaded and vectorised.
reduced
    The reduced roll model, eq. (30a): its right-hand side and RK4 loop.
coupled
    The coupled heave-sway-roll model, eqs (25)-(28): its right-hand side (the clip
    of every station against its own surface) and RK4 loop.
"""
