"""Rendering throughput on this machine: frames/s at 640x480 and 1280x720, with and without
overlays and shadows, plus the end-to-end time of the pipe-crossing run with its video.

Usage::

    .venv/bin/python benchmarks/render.py [--frames 60] [--skip-end-to-end]
        [--trajectory results/pipe_crossing/trajectory.npz]

Prints a markdown table and writes it to ``benchmarks/results/render.md``. The frame rate counts
everything per frame except encoding (pose, forward kinematics, scene update, overlays,
rasterisation, read-back); the "with encoding" rows write an H.264 mp4 as ``softsim render``
does. The machine is shared: run it when nothing else is busy and say so when it was not.
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from softsim.render import (  # noqa: E402
    FrameRenderer,
    RenderOptions,
    Replay,
    load_replay,
    render_frame,
    render_video,
)
from softsim.trajectory import Trajectory  # noqa: E402

SCENARIO = ROOT / "scenarios" / "pipe_crossing.toml"


def cpu_name() -> str:
    """CPU model and core count from /proc/cpuinfo (Linux)."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return platform.processor() or "unknown CPU"
    names = [ln.split(":", 1)[1].strip() for ln in text.splitlines() if ln.startswith("model name")]
    return f"{names[0] if names else 'unknown CPU'}, {len(names) or os.cpu_count()} cores"


def gl_renderer() -> str:
    """The OpenGL renderer string of the current context (llvmpipe = Mesa on the CPU)."""
    try:
        from OpenGL import GL

        return GL.glGetString(GL.GL_RENDERER).decode()
    except Exception as exc:  # only informative
        return f"unknown ({type(exc).__name__})"


def synthetic_replay() -> Replay:
    """The default scene with the arm sliding in and bending (when no trajectory is given)."""
    from softsim.design import ArmDesign
    from softsim.mjcf import scene_spec
    from softsim.mjcf.arm import joint_qpos_for_config

    design = ArmDesign()
    model = scene_spec(design).compile()
    n = 121
    t = np.linspace(0.0, 4.0, n)
    qpos = np.tile(model.qpos0, (n, 1))
    slide = model.joint("insertion")
    for k, tk in enumerate(t):
        config = np.array([[0.3 * tk / 4, 0.0], [0.6 * tk / 4, 1.0], [0.9 * tk / 4, 2.0]])
        for name, angle in joint_qpos_for_config(model, design, config).items():
            qpos[k, model.joint(name).qposadr[0]] = angle
        qpos[k, slide.qposadr[0]] = 0.3 * tk / 4
    zeros = np.zeros((n, 3))
    traj = Trajectory(
        time=t,
        tip_position=zeros,
        tip_reference=zeros,
        qpos=qpos,
        backbone=np.zeros((n, 2, 3)),
        backbone_planned=np.zeros((n, 2, 3)),
        backbone_arclength=np.zeros(2),
        path_points=np.c_[zeros[:, :2], t / 10],
        meta={"scenario_name": "synthetic"},
    )
    return Replay(traj, model)


def fps(replay: Replay, options: RenderOptions, frames: int) -> float:
    """Frames per second of render_frame over ``frames`` instants spread over the run."""
    times = np.linspace(replay.start, replay.end, frames)
    with FrameRenderer(
        replay.model,
        options.width,
        options.height,
        quality=options.quality,
        shadows=options.shadows,
    ) as r:
        render_frame(r, replay, float(times[0]), options)  # warm-up (shaders, textures)
        start = time.perf_counter()
        for t in times:
            render_frame(r, replay, float(t), options)
        return frames / (time.perf_counter() - start)


def encode_fps(replay: Replay, options: RenderOptions, frames: int) -> float:
    """Frames per second of a whole render_video (render + H.264 encode) of ``frames`` frames."""
    duration = replay.end - replay.start
    opts = RenderOptions(**{**options.__dict__, "fps": frames / max(duration, 1e-9) * 0.999})
    with tempfile.TemporaryDirectory() as tmp:
        result = render_video(replay, Path(tmp) / "bench.mp4", opts)
    return result.frames_per_second


def end_to_end(folder: Path) -> tuple[str, float | None, str]:
    """Time ``softsim run scenarios/pipe_crossing.toml --render`` in a fresh interpreter."""
    if not SCENARIO.exists():
        return "not run", None, f"{SCENARIO.relative_to(ROOT)} does not exist yet"
    softsim = ROOT / ".venv" / "bin" / "softsim"
    cmd = [str(softsim), "run", str(SCENARIO), "--out", str(folder), "--render"]
    start = time.perf_counter()
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - start
    tail = (proc.stdout + proc.stderr).strip().splitlines()[-3:]
    if proc.returncode not in (0, 1):
        return "failed", wall, " / ".join(tail)
    return "completed" if proc.returncode == 0 else "ran (scenario failed)", wall, " / ".join(tail)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--trajectory", help="trajectory.npz to render (default: synthetic)")
    parser.add_argument("--skip-end-to-end", action="store_true")
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "render.md"))
    args = parser.parse_args()

    replay = load_replay(args.trajectory) if args.trajectory else synthetic_replay()
    with FrameRenderer(replay.model, 64, 64):
        renderer_name = gl_renderer()
    lines = [
        "# Rendering benchmark",
        "",
        f"- CPU: {cpu_name()}; no GPU; MUJOCO_GL={os.environ['MUJOCO_GL']} "
        f"(OpenGL renderer: {renderer_name})",
        f"- MuJoCo {mujoco.__version__}, Python {platform.python_version()}; scene: "
        f"{replay.name} ({replay.model.ngeom} geoms, {replay.model.ntendon} tendons); "
        f"{args.frames} frames per row",
        "",
        "| size | layout | overlays | shadows | multisampling | frames/s | with H.264 encoding |",
        "|---|---|---|---|---|---:|---:|",
    ]
    print("\n".join(lines), flush=True)
    cases = []
    for w, h in ((640, 480), (1280, 720)):
        for layout in ("single", "side-by-side"):
            for overlays in (True, False):
                for quality, shadows in (("fast", False), ("fast", True), ("good", True)):
                    if layout == "side-by-side" and (not overlays or shadows):
                        continue
                    if quality == "good" and (not overlays):
                        continue
                    cases.append((w, h, layout, overlays, quality, shadows))
    for w, h, layout, overlays, quality, shadows in cases:
        opts = RenderOptions(
            width=w,
            height=h,
            layout=layout,
            quality=quality,
            shadows=shadows,
            overlays=RenderOptions().overlays if overlays else (),
        )
        rate = fps(replay, opts, args.frames)
        enc = (
            f"{encode_fps(replay, opts, args.frames):.1f}"
            if quality == "fast" and not shadows
            else ""
        )
        samples = "4x" if quality == "good" else "off"
        row = (
            f"| {w}x{h} | {layout} | {'on' if overlays else 'off'} | "
            f"{'on' if shadows else 'off'} | {samples} | {rate:.1f} | {enc} |"
        )
        lines.append(row)
        print(row, flush=True)
    if not args.skip_end_to_end:
        with tempfile.TemporaryDirectory() as tmp:
            status, wall, tail = end_to_end(Path(tmp))
        lines += ["", "## End to end", ""]
        cmd = "softsim run scenarios/pipe_crossing.toml --render"
        if wall is None:
            lines.append(f"`{cmd}`: {status} ({tail})")
        else:
            lines.append(
                f"`{cmd}`: {status} in {wall:.1f} s wall time (physics, plots, "
                f"1280x720 video and stills). Last output: {tail}"
            )
        print("\n".join(lines[-3:]))
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.partial")
    tmp.write_text("\n".join(lines) + "\n")
    os.replace(tmp, out)
    print(f"\nwrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
