"""Speed against error, in numpy: the curves the Plots panel draws and the
error statistics of a shading mode against the per-fragment reference."""
