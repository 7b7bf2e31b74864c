"""The window's files, part of app/ui's base below app.ui.state: where they
live (paths.py), what an opened file is (opened.py), and the session and
settings kept between runs (session.py, settings.py)."""
