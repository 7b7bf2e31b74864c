"""The 3D view: drawing it, the camera and mouse, its panes, GPU timing and screenshots."""
