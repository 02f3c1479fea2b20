"""Command line: argument parsing, printing and the wording of user errors.

Each topic has a module ``cmd_<topic>.py`` with a ``register(subparsers)``
function; :mod:`hullsim.ui.cli` collects them.  The physics and the figures a command
module calls are declared at its top with :func:`hullsim.ui.lazy.lazy_module` and loaded
when a command runs, so that ``hullsim --help`` answers at once.
"""
