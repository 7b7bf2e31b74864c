"""Panels: each a function (UiState, Widgets) -> UiState calling only widgets."""
