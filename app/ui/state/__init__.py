"""The window's state as plain data and what changes it: requests carried out, commands (the one
key table), the session, settings and the files they live in."""
