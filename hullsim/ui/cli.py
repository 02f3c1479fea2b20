"""Entry point of the ``hullsim`` command.

User errors (:class:`hullsim.errors.HullsimError`, bad options) end in one line on
stderr and exit status 2; anything else is a bug and keeps its traceback.
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys
import warnings

from hullsim.errors import HullsimError

#: Command modules, each with ``register(subparsers)``.
COMMAND_MODULES = [
    "hullsim.ui.cmd_hydro",
    "hullsim.ui.cmd_motion",
    "hullsim.ui.cmd_dynamics",
    "hullsim.ui.cmd_basins",
    "hullsim.ui.cmd_validate",
]


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        sys.stderr.write(f"{self.prog}: error: {message}\n")
        raise SystemExit(2)


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser with every registered command."""
    from hullsim import __version__

    parser = _Parser(
        prog="hullsim",
        description="Froude-Krylov ship capsize simulation (Thompson, Rainey & Soliman 1992).",
    )
    parser.add_argument("--version", action="version", version=f"hullsim {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in COMMAND_MODULES:
        try:
            mod = importlib.import_module(name)
        except ModuleNotFoundError as exc:  # a command module still being written
            if exc.name != name:
                raise
            continue
        mod.register(sub)
    return parser


def _warning_line(message, category, filename, lineno, file=None, line=None) -> None:
    sys.stderr.write(f"hullsim: warning: {message}\n")


def _terminate(signum, frame) -> None:
    from hullsim.io import TERMINATING

    TERMINATING.set()
    raise KeyboardInterrupt


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    warnings.showwarning = _warning_line
    # a terminated run unwinds like an interrupted one: files being written are removed
    signal.signal(signal.SIGTERM, _terminate)
    try:
        return int(args.func(args) or 0)
    except HullsimError as exc:
        sys.stderr.write(f"hullsim {args.command}: error: {exc}\n")
        return 2
    except KeyboardInterrupt:
        sys.stderr.write("hullsim: interrupted\n")
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
