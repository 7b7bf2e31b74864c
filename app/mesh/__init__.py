"""Mesh loading and preparation: numpy arrays in float64, no GL, no trimesh at import."""
from .errors import MeshError
from .load import load_mesh, read_mesh
from .model import MeshData, PreparedMesh
from .prepare import prepare

__all__ = ["MeshError", "MeshData", "PreparedMesh", "load_mesh", "read_mesh", "prepare"]
