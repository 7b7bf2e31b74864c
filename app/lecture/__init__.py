"""The lecture itself: its figures (a)–(e) rendered by the project's renderer,
the specular lobe, and the guided tour's steps. Data files live beside this
package (figures/*.json scenes, tour/*.json steps) and are read through
importlib.resources, so an installed copy finds them."""
