"""Float64 numpy mathematics of the model: transforms, the lighting equation,
and a ray-cast reference. Independent of the GPU code, so tests can check one
against the other."""
