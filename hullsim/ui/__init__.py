"""Command line: argument parsing, printing and the wording of user errors.

Each topic has a module ``cmd_<topic>.py`` with a ``register(subparsers)``
function; :mod:`hullsim.ui.cli` collects them.  Physics is imported lazily inside
the command functions so that ``hullsim --help`` answers at once.
"""
