"""How far a shading mode's picture is from the per-fragment reference, in
numpy: what the reference is (reference.py), the error statistics
(error_stats.py) and the heat map's colours (heat_map.py)."""
