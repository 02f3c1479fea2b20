"""Pictures of hullsim results: matplotlib figures and rerun recordings.

Imported only by the command line, lazily; the physics never imports it.
"""

from __future__ import annotations

import os
from typing import Any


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

    import matplotlib.pyplot as plt

    from hullsim.io import atomic_path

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
