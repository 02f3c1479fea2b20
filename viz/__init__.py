"""Pictures of hullsim results: matplotlib figures and rerun recordings.

Imported only by the command line, lazily; the physics never imports it.
"""

from __future__ import annotations

import os
from typing import Any

from hullsim.io import atomic_path


def _writable_dir(path: str) -> bool:
    """Whether ``path`` is (or can be made) a directory this process can write in."""
    try:
        os.makedirs(path, exist_ok=True)
    except OSError:
        return False
    return os.access(path, os.W_OK | os.X_OK)


def _configure_matplotlib() -> None:
    """Prepare matplotlib's import for a command that only writes files.

    Where its configuration directory (``MPLCONFIGDIR``, else ``~/.config/matplotlib``)
    cannot be written (no home, a read-only one), a per-user one under the temporary
    directory is given, so that its font cache is kept between runs and it does not
    print its two-line warning; its other warnings of the kind are kept off stderr (a
    command's messages are one line each).  A backend in ``MPLBACKEND`` that matplotlib
    does not know (which fails its import) is warned of and replaced by Agg.
    """
    import logging
    import sys
    import tempfile
    import warnings

    if "matplotlib" in sys.modules:
        return
    logging.getLogger("matplotlib").setLevel(logging.ERROR)
    default = os.path.join(
        os.environ.get("XDG_CONFIG_HOME") or os.path.expanduser("~/.config"), "matplotlib"
    )
    if not _writable_dir(os.environ.get("MPLCONFIGDIR") or default):
        uid = getattr(os, "getuid", lambda: "user")()
        try:
            own = os.path.join(tempfile.gettempdir(), f"hullsim-matplotlib-{uid}")
        except OSError:  # no usable temporary directory: matplotlib makes do
            own = ""
        if own and _writable_dir(own):
            os.environ["MPLCONFIGDIR"] = own
    backend = os.environ.pop("MPLBACKEND", None)
    try:
        import matplotlib
    finally:
        if backend is not None:
            os.environ["MPLBACKEND"] = backend
    if backend:
        try:
            matplotlib.rcParams["backend"] = backend
        except ValueError:
            warnings.warn(
                f"MPLBACKEND={backend!r} is not a matplotlib backend: the figures are drawn "
                "with Agg",
                stacklevel=3,
            )
            matplotlib.rcParams["backend"] = "agg"
            os.environ["MPLBACKEND"] = "agg"


def pyplot() -> Any:
    """``matplotlib.pyplot`` with the Agg backend (hullsim writes image files; it opens no
    window), matplotlib configured first by :func:`_configure_matplotlib` (once, on the
    first figure: a command that draws nothing does not import matplotlib)."""
    _configure_matplotlib()  # (nothing once matplotlib is imported)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_png(fig: Any, path: str | os.PathLike[str], **savefig: Any) -> None:
    """Write a matplotlib figure as a PNG, atomically (:func:`hullsim.io.atomic_path`:
    complete or absent), and close it.

    A file name that does not end in ``.png`` (any case) is warned of: the image is a PNG
    whatever the name says (``plot.pdf`` would be a PNG under a PDF's name).

    Parameters
    ----------
    fig
        The figure.
    path
        The file.
    **savefig
        Further arguments of ``Figure.savefig`` (``dpi``, ``bbox_inches``).
    """
    import warnings
    from pathlib import Path

    plt = pyplot()

    try:
        with atomic_path(path, suffix=".png") as tmp:
            fig.savefig(tmp, format="png", **savefig)
    finally:
        plt.close(fig)
    suffix = Path(path).suffix  # once written (an unwritable path is its one error)
    if suffix.lower() != ".png":
        warnings.warn(
            f"{os.fspath(path)} is written as a PNG image, whatever its name "
            f"({'no extension' if not suffix else 'extension ' + suffix}) says",
            stacklevel=3,
        )
