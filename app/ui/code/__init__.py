"""The code view: the GLSL program drawing the current frame, its uniforms
(the scene's among them draggable) and formula (6) at the probed pixel."""
