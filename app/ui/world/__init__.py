"""The World view: the scene seen from outside (the camera's frustum, every
light with its cone and soft edge, the probed point's vectors), and the
light gizmo used in both views."""
