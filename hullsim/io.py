"""Output files that are complete or absent.

Every file hullsim writes goes through :func:`atomic_write`: the content is
written to a temporary name in the target's directory and renamed over the
target only once it is complete, so an interrupted run never leaves a
half-written file behind.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from hullsim.errors import HullsimError

#: Set when the process is asked to terminate: no file is completed after that, even
#: where a library swallowed the KeyboardInterrupt that the signal raised.
TERMINATING = threading.Event()


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str], suffix: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it to ``path`` on success.

    Parameters
    ----------
    path
        The final file name.
    suffix
        Suffix of the temporary name (defaults to the target's, so that
        libraries that choose a format by extension still do so).

    Yields
    ------
    Path
        Where to write.  On an exception the temporary file is removed and the
        target is left untouched.

    Raises
    ------
    HullsimError
        When the target's directory does not exist (it is not created: a mistyped
        path is an error), the target is a directory, a device or a pipe, or the file
        cannot be written (a full disk, a quota, a read-only place).
    """
    target = Path(path)
    if not target.parent.exists():
        raise HullsimError(f"cannot write {target}: no directory {target.parent}")
    if not target.parent.is_dir():
        raise HullsimError(f"cannot write {target}: {target.parent} is not a directory")
    if target.is_dir():
        raise HullsimError(f"cannot write {target}: it is a directory")
    if target.exists() and not target.is_file():
        raise HullsimError(
            f"cannot write {target}: it is not a regular file (a device or a pipe), and a "
            "file is written beside its target and renamed into place, which would replace it"
        )
    try:
        fd, tmp = tempfile.mkstemp(
            prefix=f".{target.name}.",
            suffix=suffix if suffix is not None else target.suffix,
            dir=target.parent,
        )
    except OSError as exc:
        raise HullsimError(f"cannot write {target}: {exc.strerror}") from None
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes it private; give it a normal file's mode
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        if TERMINATING.is_set():
            raise KeyboardInterrupt
        try:
            os.replace(tmp_path, target)
        except OSError as exc:
            raise HullsimError(f"cannot write {target}: {exc.strerror}") from None
    except BaseException as exc:
        with contextlib.suppress(FileNotFoundError):
            tmp_path.unlink()
        if isinstance(exc, OSError) and not isinstance(exc, BrokenPipeError):
            # a full disk, a quota, a failing device while writing: the target is untouched
            raise HullsimError(f"cannot write {target}: {exc.strerror or exc}") from None
        raise


def write_text(path: str | os.PathLike[str], text: str) -> None:
    """Write ``text`` to ``path`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def write_json(path: str | os.PathLike[str], obj: Any) -> None:
    """Write ``obj`` as indented JSON to ``path`` atomically (see :func:`dumps`)."""
    text = dumps(obj)  # before the file is opened: a refused value leaves no file
    write_text(path, text + "\n")


def _jsonable(obj: Any) -> Any:
    """Convert numpy scalars and arrays for :mod:`json`."""
    import numpy as np

    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def dumps(obj: Any) -> str:
    """JSON text of ``obj`` with numpy values converted; strict JSON only.

    A NaN or an infinity is not JSON (``json`` would write ``NaN``, ``Infinity``, which
    strict readers refuse), and in hullsim's results it is never a legitimate value:
    where a quantity can be missing (no threshold, no attractor) the result holds
    ``None`` (null) explicitly.

    Raises
    ------
    ValueError
        If ``obj`` holds a non-finite number, naming where (``$.integrals.damping``).
        This is a bug in the caller, not a user error.
    """
    try:
        return json.dumps(obj, indent=2, default=_jsonable, allow_nan=False)
    except ValueError as exc:
        if "Out of range float" not in str(exc):  # another ValueError: a circular reference
            raise
        where = _nonfinite_path(obj, "$") or ("an unknown place", math.nan)
        raise ValueError(
            f"refusing to write a non-finite number to JSON at {where[0]} ({where[1]!r}): "
            "a result must hold None where a value is missing"
        ) from exc


def _nonfinite_path(obj: Any, path: str) -> tuple[str, float] | None:
    """Path and value of the first non-finite number in ``obj``, or None."""
    import numpy as np

    if isinstance(obj, (np.ndarray, np.generic)):
        obj = obj.tolist()
    if isinstance(obj, float):
        return None if math.isfinite(obj) else (path, obj)
    if isinstance(obj, dict):
        for k, v in obj.items():
            found = _nonfinite_path(v, f"{path}.{k}")
            if found:
                return found
    elif isinstance(obj, (list, tuple)):
        for i, v in enumerate(obj):
            found = _nonfinite_path(v, f"{path}[{i}]")
            if found:
                return found
    return None
