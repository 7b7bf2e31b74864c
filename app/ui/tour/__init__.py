"""The lecture tour window (Help → Lecture tour): the lecture's steps, each
setting up its scene and view, in English or Spanish (app.lecture.tour)."""
