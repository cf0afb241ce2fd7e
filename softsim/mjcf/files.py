"""Write the default arm, NESF and scene as MJCF files with their meshes.

:func:`write_models` (``softsim model -o models/``) writes ``arm.xml``, ``nesf.xml``,
``scene.xml`` and ``meshes/*.stl`` (referenced relatively from the XML files). The output is
deterministic, so the committed files in ``models/`` can be compared byte for byte with a fresh
run. Load them with ``python -m mujoco.viewer --mjcf models/scene.xml`` or
``mujoco.MjModel.from_xml_path``.
"""

from __future__ import annotations

import os
from pathlib import Path

import mujoco
import numpy as np
import trimesh

from softsim.atomic import write_bytes
from softsim.design import ArmDesign
from softsim.errors import InputError
from softsim.mjcf import EnvironmentDesign, arm_spec, environment_spec, scene_spec

MESH_DIR = "meshes"


def _externalise_meshes(spec: mujoco.MjSpec, outdir: Path, written: dict[str, bytes]) -> None:
    """Move every in-memory mesh of the spec into ``outdir/meshes/<name>.stl``."""
    for mesh in spec.meshes:
        verts = np.asarray(mesh.uservert, dtype=float).reshape(-1, 3)
        if verts.size == 0:
            continue
        faces = np.asarray(mesh.userface, dtype=np.int64).reshape(-1, 3)
        data = trimesh.exchange.stl.export_stl(trimesh.Trimesh(verts, faces, process=False))
        rel = f"{MESH_DIR}/{mesh.name}.stl"
        if rel in written and written[rel] != data:
            raise InputError(f"meshes: two different meshes are both named {mesh.name!r}")
        if rel not in written:
            write_bytes(outdir / rel, data)
            written[rel] = data
        mesh.uservert = []
        mesh.userface = []
        mesh.file = rel


def write_models(
    outdir: str | os.PathLike[str],
    design: ArmDesign | None = None,
    environment: EnvironmentDesign | None = None,
) -> list[Path]:
    """Write arm.xml, nesf.xml, scene.xml and their meshes into ``outdir``; return the paths."""
    out = Path(outdir)
    if out.exists() and not out.is_dir():
        raise InputError(f"--output: expected a directory, got the file {str(out)!r}")
    out.mkdir(parents=True, exist_ok=True)
    written: dict[str, bytes] = {}
    files: list[Path] = []
    for name, spec in (
        ("arm.xml", arm_spec(design)),
        ("nesf.xml", environment_spec(environment)),
        ("scene.xml", scene_spec(design, environment)),
    ):
        _externalise_meshes(spec, out, written)
        spec.modelfiledir = str(out.resolve())
        xml = spec.to_xml()
        write_bytes(out / name, xml.encode("utf-8"))
        files.append(out / name)
    files.extend(out / rel for rel in sorted(written))
    for name in ("arm.xml", "nesf.xml", "scene.xml"):
        try:
            mujoco.MjModel.from_xml_path(str(out / name))
        except ValueError as exc:  # pragma: no cover - a generator bug, not a user error
            raise RuntimeError(f"{out / name}: written model does not load: {exc}") from exc
    return files
