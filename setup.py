"""Only what pyproject.toml cannot say: the top-level presets/ folder (the one a
user opens to see and edit the materials) ships inside the package as
app/presets, mapped here rather than copied, so git holds one copy.
pyproject.toml's [tool.setuptools] can list packages or find them, not both.
Namespace packages: the data folders (app/shaders, app/data, …) hold no
__init__.py and are packages of their own in the wheel."""
from setuptools import find_namespace_packages, setup

setup(packages=find_namespace_packages(include=["app", "app.*"], exclude=["*.__pycache__"]) + ["app.presets"],
      package_dir={"app.presets": "presets"})
