"""The Sweep window: one or two parameters across their values as a grid of
thumbnails, rendered by app.sweep's worker processes while the window runs."""
