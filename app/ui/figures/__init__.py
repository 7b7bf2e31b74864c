"""Help → Lecture figures: the lecture's seven figures (app.lecture.gallery)
in a window, each with its sentence, and written to a folder on request."""
