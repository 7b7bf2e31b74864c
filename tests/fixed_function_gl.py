"""Draws a mesh with OpenGL 1.x fixed-function lighting (glLight, glMaterial,
glLightModel: GL 1.5 §2.14.1) in Mesa's compatibility profile, headless under
EGL, and saves the 8-bit picture. Run as its own process (`python
fixed_function_gl.py IN.npz OUT.npy`): PyOpenGL's EGL platform is chosen at
import, and the test process already holds moderngl's core-profile context.

IN.npz holds positions, normals, faces (float64/int), model_view and
projection (4×4, row-major), width, height, background, two_sided, the
material (ambient, diffuse, specular, emission, shininess), global_ambient and
view (4×4, the world-to-eye matrix) and per light: light_in_world (whether
position and direction are in world space, moved by `view` as glLight moves
them, or already in eye space), position (x, y, z, w), spot_direction,
spot_cutoff, spot_exponent, attenuation, ambient, diffuse, specular."""
from __future__ import annotations

import ctypes
import os
import sys

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")

import numpy as np  # noqa: E402
from OpenGL import EGL, GL  # noqa: E402


EGL_PLATFORM_SURFACELESS_MESA = 0x31DD  # EGL_MESA_platform_surfaceless: no window system needed


def headless_display():
    from OpenGL.EGL.EXT.platform_base import eglGetPlatformDisplayEXT
    return eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL.EGL_DEFAULT_DISPLAY, None)


def compatibility_context(width: int, height: int):
    """An OpenGL (not ES) context without a core profile, on a pbuffer."""
    display = headless_display()
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(display, ctypes.pointer(major), ctypes.pointer(minor)):
        raise RuntimeError("eglInitialize failed")
    attributes = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
                  EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8, EGL.EGL_DEPTH_SIZE, 24,
                  EGL.EGL_NONE]
    config, count = EGL.EGLConfig(), EGL.EGLint()
    EGL.eglChooseConfig(display, (EGL.EGLint * len(attributes))(*attributes), ctypes.pointer(config), 1,
                        ctypes.pointer(count))
    if count.value < 1:
        raise RuntimeError("no EGL config for a desktop-GL pbuffer")
    size = [EGL.EGL_WIDTH, width, EGL.EGL_HEIGHT, height, EGL.EGL_NONE]
    surface = EGL.eglCreatePbufferSurface(display, config, (EGL.EGLint * len(size))(*size))
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    context = EGL.eglCreateContext(display, config, EGL.EGL_NO_CONTEXT, None)  # default: compatibility
    if not EGL.eglMakeCurrent(display, surface, surface, context):
        raise RuntimeError("eglMakeCurrent failed")
    return display


def set_lights(data) -> None:
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [*data["global_ambient"], 1.0])
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_FALSE)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE if data["two_sided"] else GL.GL_FALSE)
    for i in range(len(data["light_position"])):
        light = GL.GL_LIGHT0 + i
        GL.glEnable(light)
        # GL moves a light's position and spot direction by GL_MODELVIEW as
        # they are given: the view matrix for a world light, none for a camera one.
        if data["light_in_world"][i]:
            GL.glLoadMatrixd(np.ascontiguousarray(data["view"].T))
        else:
            GL.glLoadIdentity()
        GL.glLightfv(light, GL.GL_POSITION, data["light_position"][i])
        GL.glLightfv(light, GL.GL_SPOT_DIRECTION, data["spot_direction"][i])
        GL.glLightf(light, GL.GL_SPOT_CUTOFF, float(data["spot_cutoff"][i]))
        GL.glLightf(light, GL.GL_SPOT_EXPONENT, float(data["spot_exponent"][i]))
        a, b, c = data["attenuation"][i]
        GL.glLightf(light, GL.GL_CONSTANT_ATTENUATION, a)
        GL.glLightf(light, GL.GL_LINEAR_ATTENUATION, b)
        GL.glLightf(light, GL.GL_QUADRATIC_ATTENUATION, c)
        for name, key in ((GL.GL_AMBIENT, "light_ambient"), (GL.GL_DIFFUSE, "light_diffuse"),
                          (GL.GL_SPECULAR, "light_specular")):
            GL.glLightfv(light, name, [*data[key][i], 1.0])


def set_material(data) -> None:
    for name, key in ((GL.GL_AMBIENT, "ambient"), (GL.GL_DIFFUSE, "diffuse"), (GL.GL_SPECULAR, "specular"),
                      (GL.GL_EMISSION, "emission")):
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, name, [*data[key], 1.0])
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, float(data["shininess"]))


def draw(data) -> np.ndarray:
    width, height = int(data["width"]), int(data["height"])
    GL.glViewport(0, 0, width, height)
    GL.glClearColor(*data["background"], 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glEnable(GL.GL_NORMALIZE)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glFrontFace(GL.GL_CCW)
    set_lights(data)
    set_material(data)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadMatrixd(np.ascontiguousarray(data["projection"].T))  # GL reads column-major
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadMatrixd(np.ascontiguousarray(data["model_view"].T))
    positions, normals = data["positions"], data["normals"]
    GL.glBegin(GL.GL_TRIANGLES)
    for face in data["faces"]:
        for k in face:
            GL.glNormal3dv(normals[k])
            GL.glVertex3dv(positions[k])
    GL.glEnd()
    GL.glFinish()
    pixels = GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
    image = np.frombuffer(pixels, dtype=np.uint8).reshape(height, width, 3)
    return image[::-1].copy()  # row 0 at the top


def main(source: str, out: str) -> None:
    data = dict(np.load(source))
    compatibility_context(int(data["width"]), int(data["height"]))
    version = GL.glGetString(GL.GL_VERSION).decode()
    if "Core" in version:
        raise RuntimeError(f"got a core-profile context ({version}): no fixed-function lighting")
    np.save(out, draw(data))
    print(version)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
