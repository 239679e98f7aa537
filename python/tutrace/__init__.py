"""Tutrace: binary mask sequences to editable animated shapes.

The C++ pipeline of the ``tutrace`` command line, called in process::

    import numpy as np, tutrace
    result = tutrace.trace(masks, theta_kf=0.5)    # masks: (frames, h, w) array
    result.shapes[0].keys                          # (K, N, 2) points at each key
    result.write("roto.nk")                        # any export format

See ``trace`` for the arguments and ``Result`` for what comes back.
"""

import os

import numpy as np

from ._tutrace import (Cancelled, Error, InputError, LimitError, OutputError, Result, Shape, formats,
                       keyword_names, parameters)
from . import _tutrace

__all__ = ["trace", "load_masks", "Result", "Shape", "Cancelled", "Error", "InputError", "LimitError", "OutputError",
           "formats", "parameters"]
__version__ = "0.1.0"


def _mask_arrays(masks):
    """The frames of `masks` as a list of C-contiguous 2-D uint8 arrays."""
    if isinstance(masks, np.ndarray):
        if masks.ndim == 2:
            frames = [masks]
        elif masks.ndim == 3:
            frames = list(masks)
        else:
            raise ValueError(f"masks must be a 3-D array (frames, height, width) or a sequence of 2-D arrays "
                             f"(got {masks.ndim} dimensions)")
    else:
        frames = [np.asarray(m) for m in masks]
    out = []
    for i, frame in enumerate(frames):
        if frame.ndim != 2:
            raise ValueError(f"masks[{i}] must be a 2-D array (got {frame.ndim} dimensions)")
        if frame.dtype == np.bool_ or frame.dtype == np.uint8:
            out.append(np.ascontiguousarray(frame).view(np.uint8))
        else:
            out.append(np.ascontiguousarray(frame != 0).view(np.uint8))
    return out


def trace(masks, *, progress=None, **params):
    """Trace a mask sequence into animated shapes.

    Parameters
    ----------
    masks : array_like, sequence of array_like, str or os.PathLike
        The matte: a 3-D array (frames, height, width), a sequence of 2-D arrays
        (bool or any number; nonzero is inside), or a folder of images or a printf
        pattern (``shot.%04d.png``) read as ``tutrace run`` reads it (label maps
        included).
    progress : callable, optional
        ``progress(stage: str, fraction: float)``, called as the trace goes on.
        Returning False cancels the trace (``Cancelled`` is raised); an exception it
        raises cancels it too and comes out of ``trace``.
    **params
        The pipeline's parameters by name (``tutrace.parameters()``; e.g. ``d_max``,
        ``l_max``, ``theta_kf``, ``shapes``, ``min_area``, ``curve``); ``preset``
        ('product' or 'paper'); ``untangle_cap``; the plate's ``fps`` (24, 23.976 or
        "24000/1001") and ``first_frame`` (the export number of the first frame;
        by default the first file's number, 0 for arrays). For a folder or pattern
        also the loader's ``threshold``, ``channel``, ``labels``, ``object``,
        ``frames`` ((first, last) or "A:B"), ``on_gap``, ``on_empty`` and
        ``max_frame_pixels``. Values as numbers, bools or the command line's text.

    Returns
    -------
    Result
        The shapes, their figures (``metrics``) and their exports (``write``).

    Raises
    ------
    TypeError
        An unknown parameter name (the message lists the valid ones) or a value of
        the wrong type.
    ValueError
        A value out of its range, with the parameter table's message.
    InputError
        Masks that cannot be traced (unreadable, of different sizes, all empty).
    Cancelled
        ``progress`` returned False.

    Notes
    -----
    The GIL is released while the masks load and the pipeline runs; ``progress``
    is called with it held, possibly from the pipeline's worker threads.
    """
    if isinstance(masks, (str, os.PathLike)):
        return _tutrace.trace_path(os.fspath(masks), progress, params)
    return _tutrace.trace_arrays(_mask_arrays(masks), progress, params)


def load_masks(path, **options):
    """Read a folder or pattern of masks as ``tutrace run`` binarizes them.

    Parameters
    ----------
    path : str or os.PathLike
        A folder of images or a printf pattern (``shot.%04d.png``).
    **options
        The loader's ``threshold``, ``channel``, ``frames``, ``on_gap``, ``on_empty``
        and ``max_frame_pixels``, as for ``trace``.

    Returns
    -------
    numpy.ndarray
        bool, (frames, height, width): the binarized frames (empty head and tail
        frames trimmed, gaps held), before cleaning.
    """
    return _tutrace.load_masks(os.fspath(path), options)
