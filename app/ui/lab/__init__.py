"""The shader lab: the user's own lighting function, compiled as they type,
measured against the exact one."""
