"""File → Export GLSL…: the current variant written as standalone GLSL."""
