"""The Lobe window (View → Lobe): the specular lobe of the material as a
polar plot in the plane of incidence, as a 3D plot over the hemisphere and on
a lit sphere whose light follows the mouse, with up to 4 materials overlaid."""
