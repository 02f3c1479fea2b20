"""The one exception class for user errors.

A :class:`HullsimError` is raised for anything the user can fix: a malformed or
impossible hull file, an impossible loading condition, a bad option.  The command
line turns it into one line on stderr and exit status 2; anything else is a bug
and keeps its traceback.
"""

from __future__ import annotations


class HullsimError(Exception):
    """A user error: bad input, impossible loading, bad option.

    Parameters
    ----------
    message
        One line that names the problem.
    source
        The file (or option) the problem is in; prefixed to the message.
    """

    def __init__(self, message: str, source: str | None = None) -> None:
        self.message = message
        self.source = source
        super().__init__(f"{source}: {message}" if source else message)
