"""OpenGL back end for off-screen rendering, chosen by ``MUJOCO_GL`` (EGL unless the user set one).

MuJoCo picks its own context class when it is first imported; a library cannot rely on being
imported first, so the context class is chosen here from the variable's value at the time a
renderer is made. Every failure becomes a :class:`RenderBackendError` that says which back ends
exist and which Debian package provides each.
"""

from __future__ import annotations

import os
from typing import Protocol

from softsim.errors import SoftsimError

#: back end -> what a Debian/Ubuntu system needs for it (apt package names).
BACKENDS: dict[str, str] = {
    "egl": "libegl1 + libegl-mesa0 (and libgl1-mesa-dri for CPU rendering through llvmpipe); "
    "on an NVIDIA machine its driver's EGL",
    "osmesa": "libosmesa6 (software rendering, slower than EGL)",
    "glfw": "libglfw3 and a display (an X server, or run under xvfb-run from the xvfb package)",
}
DEFAULT_BACKEND = "egl"


class RenderBackendError(SoftsimError):
    """No usable OpenGL back end: the message names the back ends and their system packages."""


def _choices() -> str:
    return "; ".join(f"MUJOCO_GL={name} needs {need}" for name, need in BACKENDS.items())


def backend_name() -> str:
    """The back end in use: ``MUJOCO_GL`` as the user set it, else ``egl``."""
    return os.environ.get("MUJOCO_GL", DEFAULT_BACKEND).strip().lower() or DEFAULT_BACKEND


def check_backend_name(name: str | None = None) -> str:
    """Return the back-end name, or raise if it is not one that renders off screen here."""
    name = backend_name() if name is None else name
    if name not in BACKENDS:
        raise RenderBackendError(
            f"MUJOCO_GL={name!r} is not an off-screen back end softsim can use; expected one of "
            f"{', '.join(BACKENDS)} ({_choices()})"
        )
    return name


def failure(name: str, exc: BaseException) -> RenderBackendError:
    """The user-facing error for a back end that was selected but did not start."""
    return RenderBackendError(
        f"MUJOCO_GL={name}: could not start OpenGL ({type(exc).__name__}: {exc}). "
        f"Install what the back end needs or pick another: {_choices()}"
    )


class GLContext(Protocol):
    """What :func:`create_context` returns: MuJoCo's EGL, OSMesa or GLFW context."""

    def make_current(self) -> None: ...

    def free(self) -> None: ...


def create_context(width: int, height: int, name: str | None = None) -> GLContext:
    """Create and make current an OpenGL context of the chosen back end (an object with
    ``make_current()`` and ``free()``)."""
    name = check_backend_name(name)
    try:
        if name == "egl":
            from mujoco.egl import GLContext
        elif name == "osmesa":
            from mujoco.osmesa import GLContext
        else:
            from mujoco.glfw import GLContext
        context = GLContext(width, height)
        context.make_current()
    except Exception as exc:
        raise failure(name, exc) from exc
    return context
