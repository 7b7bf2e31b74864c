"""numpy's floating-point warnings kept off stderr.

A user's extreme but valid input (an OBJ with coordinates of 1e308) makes
intermediate overflows that the code already handles (non-finite results
are refused or replaced before anything reaches a pixel); numpy's
"RuntimeWarning: overflow encountered" lines would only be noise around the
command's one line. The commands and the window run inside `quiet_numpy()`;
the library (app.api) leaves a caller's numpy settings alone.
"""
from __future__ import annotations

import contextlib
import warnings


@contextlib.contextmanager
def quiet_numpy():
    import numpy as np
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.filterwarnings("ignore", category=RuntimeWarning, module=r"numpy(\.|$)")
        warnings.filterwarnings("ignore", category=RuntimeWarning, module=r"app(\.|$)")
        yield


def quiet_numpy_for_good() -> None:
    """The same for the rest of a process's life (a sweep's worker)."""
    import numpy as np
    np.seterr(all="ignore")
    warnings.filterwarnings("ignore", category=RuntimeWarning, module=r"numpy(\.|$)")
    warnings.filterwarnings("ignore", category=RuntimeWarning, module=r"app(\.|$)")
