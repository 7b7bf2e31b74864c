"""`lighting-explorer bench`: speed against error of the three shading modes on
the icosphere, measured against the analytic unit sphere, and the cost of one
do-everything program against the specialised variants.

Data flows one way: config → scenes → measure (GL) → summary → plot/report.
"""
