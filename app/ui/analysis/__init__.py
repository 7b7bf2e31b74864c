"""The speed-against-error tools: compare, error map, probe and plots: their state, drawing, input,
panel rows and window."""
