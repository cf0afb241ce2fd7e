"""Broken inputs, table-driven: each one is refused with exit code 2 and ONE line on stderr that
names the field at fault, before any physics runs (issue 14, parts 1 and 2).

Each case is a scenario file (a shipped-like base with one change) or a command line, run through
:func:`softsim.cli.main` in-process; a case passes when the command returns 2, prints exactly one
line on stderr and that line holds every expected word.
"""

from __future__ import annotations

import textwrap
import tomllib
from collections.abc import Callable
from pathlib import Path

import pytest

from softsim import cli, scenario

TARGETS = """
description = "reliability case"
[physics]
placement = "upright"
[plan]
kind = "targets"
targets = [[0.4, 0.3, 0.4]]
"""

TRACTION = """
description = "reliability case"
[environment]
hole_diameter = 0.030
pipe_inner_radius = 0.030
[plan]
kind = "traction"
method = "head"
path = [{ straight = 0.10 }, { arc = { radius = 0.35, angle_deg = 60.0 } }]
"""


def with_table(base: str, table: str, body: str) -> str:
    """``base`` with ``body`` added to its ``[table]`` (the table added at the end if absent)."""
    header = f"[{table}]"
    if header in base:
        return base.replace(header, f"{header}\n{body}", 1)
    return f"{base}\n{header}\n{body}\n"


def text(base: str, table: str, body: str) -> Callable[[Path], bytes]:
    return lambda tmp: textwrap.dedent(with_table(base, table, body)).encode()


def raw(data: bytes) -> Callable[[Path], bytes]:
    return lambda tmp: data


MANY_TARGETS = "targets = [" + ", ".join(["[0.4, 0.3, 0.4]"] * 10_001) + "]"

# (id, file contents, extra command-line arguments, words the one line must hold)
FILE_CASES = [
    ("binary", raw(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\xff\xd8"), [], ["not UTF-8"]),
    ("utf16-bom", raw('description = "x"\n'.encode("utf-16")), [], ["UTF-16", "UTF-8"]),
    ("utf32-bom", raw('description = "x"\n'.encode("utf-32")), [], ["UTF-32"]),
    ("nul-byte", raw(b'description = "x\x00"\n'), [], ["binary"]),
    ("latin-1", raw('description = "d\xe9j\xe0"\n'.encode("latin-1")), [], ["not UTF-8"]),
    ("bad-toml", raw(b"description = \n[plan\n"), [], ["not valid TOML"]),
    (
        "deep-nesting",
        raw(b'description = "x"\n[arm]\nsegment_lengths = ' + b"[" * 3000 + b"]" * 3000),
        [],
        ["nested too deeply"],
    ),
    (
        "vertebrae-100000",
        text(TARGETS, "arm", "vertebrae_per_segment = 100000"),
        [],
        ["[arm]", "vertebrae_per_segment", "MAX_ARM_BODIES"],
    ),
    (
        "links-1e20",
        text(TARGETS, "arm", "links_per_vertebra = 99999999999999999999"),
        [],
        ["[arm]", "links_per_vertebra", "MAX_ARM_BODIES"],
    ),
    (
        "segments-13",
        text(
            TARGETS,
            "arm",
            "vertebrae_per_segment = 2\nsegment_lengths = [" + ", ".join(["0.1"] * 13) + "]",
        ),
        [],
        ["segment_lengths", "MAX_SEGMENTS"],
    ),
    (
        "hole-tolerance-1e-12",
        text(TRACTION, "environment", "hole_tolerance = 1e-12"),
        [],
        ["[environment]", "hole_tolerance", "MAX_HOLE_PIECES"],
    ),
    (
        "hole-pieces-100000",
        text(TRACTION, "environment", "hole_pieces = 100000"),
        [],
        ["hole_pieces", "MAX_HOLE_PIECES"],
    ),
    (
        "pipe-spacing-1e-6",
        text(TRACTION, "environment", "pipe_spacing = 1e-6"),
        [],
        ["[environment]", "pipe_spacing", "MAX_ENVIRONMENT_BOXES"],
    ),
    (
        "pipe-pieces-100000",
        text(TRACTION, "environment", "pipe_pieces = 100000"),
        [],
        ["[environment]", "pipe_pieces", "MAX_PIPE_PIECES"],
    ),
    (
        "samples-1e8",
        text(
            "description = 'x'\n[plan]\nkind = 'line'\nstart = [0.4, 0.3, 0.4]\n"
            "end = [0.4, 0.3, 0.3]\n",
            "plan",
            "samples = 100000000",
        ),
        [],
        ["[plan]", "samples", "MAX_SAMPLES"],
    ),
    (
        "targets-10001",
        text(TARGETS.replace("targets = [[0.4, 0.3, 0.4]]", MANY_TARGETS), "plan", ""),
        [],
        ["[plan]", "targets", "MAX_TARGETS"],
    ),
    (
        "plan-too-long",
        text(
            TARGETS.replace("[[0.4, 0.3, 0.4]]", "[" + ", ".join(["[0.4, 0.3, 0.4]"] * 10) + "]"),
            "plan",
            "move_time = 600.0",
        ),
        [],
        ["[plan] targets", "lasts", "MAX_DURATION"],
    ),
    (
        "traction-steps",
        text(
            TRACTION.replace("{ straight = 0.10 }, ", "{ straight = 3.0 }, "), "plan", "du = 1e-4"
        ),
        [],
        ["[plan]", "du", "MAX_TRACTION_STEPS"],
    ),
    (
        "physics-steps",
        text(with_table(TARGETS, "physics", "timestep = 2e-5"), "run", "duration = 3000.0"),
        [],
        ["[run] duration", "MAX_PHYSICS_STEPS"],
    ),
    (
        "recorded-samples",
        text(TARGETS, "run", "duration = 3600.0\nrecord_rate = 2000.0"),
        [],
        ["[run] duration", "MAX_RECORDED_SAMPLES"],
    ),
    (
        "duration-1e12",
        text(TARGETS, "run", ""),
        ["--duration", "1e12"],
        ["--duration", "MAX_DURATION"],
    ),
    (
        "name-escapes",
        raw(('name = "../../x"\n' + TARGETS).encode()),
        [],
        ["[] name", "../../x", "one folder name"],
    ),
    (
        "hole-20mm",
        text(TRACTION.replace("hole_diameter = 0.030", "hole_diameter = 0.020"), "plan", ""),
        [],
        ["[environment]", "hole_diameter", "0.02", "outer_radius", "0.5 mm", "allow_collisions"],
    ),
    (
        "outer-radius-0.5",
        text(TRACTION, "arm", "outer_radius = 0.5"),
        [],
        ["[environment]", "hole_diameter", "outer_radius 0.5"],
    ),
    (
        "obstacle-on-arm",
        text(
            TRACTION,
            "environment",
            "obstacles = [{ center = [0.0, 0.0, -0.2], half_size = [0.02, 0.02, 0.02] }]",
        ),
        [],
        ["[environment]", "obstacles[0]", "allow_collisions"],
    ),
    (
        "obstacle-free-space",
        text(
            TARGETS,
            "environment",
            "obstacles = [{ center = [0.0, 0.011, -0.5], "
            "half_size = [0.01, 0.01, 0.01], euler_deg = [0, 0, 45] }]",
        ),
        [],
        ["obstacles[0]"],
    ),
    (
        "path-through-the-enclosure",
        text(TRACTION.replace("pipe_inner_radius = 0.030", "pipe = false"), "plan", ""),
        [],
        ["[environment] enclosure_size", "past the enclosure's +z wall", "allow_collisions"],
    ),
    (
        "backbone-wider-than-arm",
        text(TARGETS, "arm.backbone", "radius = 0.02"),
        [],
        ["[arm.backbone]", "radius", "pitch_radius"],
    ),
    (
        "discs-thicker-than-spacing",
        text(TARGETS, "arm", "disc_thickness = 0.03"),
        [],
        ["[arm]", "disc_thickness", "spacing"],
    ),
    (
        "expect-negative",
        text(TARGETS, "expect", "tip_error_final_mm = -1"),
        [],
        ["[expect]", "tip_error_final_mm", "-1", ">= 0"],
    ),
    (
        "expect-clearance",
        text(TRACTION, "expect", "hole_clearance_min_mm = 5.0"),
        [],
        ["[expect]", "hole_clearance_min_mm", "2.5"],
    ),
    (
        "unreachable-target",
        text(
            TARGETS.replace("[[0.4, 0.3, 0.4]]", "[[0.4, 0.3, 0.4], [2.0, 0.0, 0.0]]"), "plan", ""
        ),
        [],
        ["[plan]", "targets[1]", "reach"],
    ),
    (
        "theta-max",
        text(TARGETS, "arm", "theta_max_deg = 20"),
        [],
        ["[plan]", "targets[0]", "[arm] theta_max", "--verbose"],
    ),
    (
        "no-backbone",
        text(
            "description = 'x'\n[plan]\nkind = 'line'\nstart = [0.0, 0.0, 0.1]\n"
            "end = [0.4, 0.3, 0.3]\n",
            "plan",
            "",
        ),
        [],
        ["[plan] start, end", "no backbone", "--verbose lists"],
    ),
    (
        "head-curvature",
        text(TRACTION.replace("radius = 0.35", "radius = 0.05"), "plan", ""),
        [],
        ["[plan] path", "curvature"],
    ),
    ("bad-duration", text(TARGETS, "run", ""), ["--duration", "soon"], ["--duration", "soon"]),
]


def run_cli(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, list[str]]:
    code = cli.main(argv)
    err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    return code, err


@pytest.mark.parametrize(
    ("contents", "extra", "words"),
    [pytest.param(c, e, w, id=i) for i, c, e, w in FILE_CASES],
)
def test_broken_scenario_is_one_line(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    contents: Callable[[Path], bytes],
    extra: list[str],
    words: list[str],
) -> None:
    path = tmp_path / "case.toml"
    path.write_bytes(contents(tmp_path))
    argv = ["run", str(path), "--out", str(tmp_path / "out"), "--quiet", *extra]
    code, err = run_cli(argv, capsys)
    assert code == 2, err
    assert len(err) == 1, err
    line = err[0]
    assert line.startswith("softsim run: error: "), line
    assert len(line) < 600, line
    for word in words:
        assert word in line, (word, line)
    assert not (tmp_path / "out" / "trajectory.npz").exists()


COMMAND_CASES = [
    ("model-proc", ["model", "-o", "/proc/softsim-x/models"], ["--output", "/proc/softsim-x"]),
    ("model-file", ["model", "-o", "{file}"], ["--output", "expected a directory"]),
    ("sweep-binary", ["sweep", "--file", "{binary}"], ["not UTF-8"]),
    ("sweep-utf16", ["sweep", "--file", "{utf16}"], []),
    ("run-missing", ["run", "{tmp}/nope.toml"], ["no such scenario file"]),
    ("run-unknown", ["run", "no_such_scenario"], ["no such scenario", "known"]),
]


@pytest.mark.parametrize(("argv", "words"), [pytest.param(a, w, id=i) for i, a, w in COMMAND_CASES])
def test_bad_command_line_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str], words: list[str]
) -> None:
    (tmp_path / "file").write_text("x")
    (tmp_path / "binary.toml").write_bytes(b"\x89PNG\r\n\x1a\n\xff\xd8\x00")
    (tmp_path / "utf16.toml").write_bytes('scenario = "x"\n'.encode("utf-16"))
    names = {
        "tmp": str(tmp_path),
        "file": str(tmp_path / "file"),
        "binary": str(tmp_path / "binary.toml"),
        "utf16": str(tmp_path / "utf16.toml"),
    }
    code, err = run_cli([a.format(**names) for a in argv], capsys)
    assert code == 2, err
    assert len(err) == 1, err
    assert err[0].startswith(f"softsim {argv[0]}: error: "), err
    for word in words:
        assert word in err[0], (word, err[0])


def test_verbose_adds_the_tried_postures(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "case.toml"
    path.write_text(with_table(TARGETS, "arm", "theta_max_deg = 20"))
    code, err = run_cli(["run", str(path), "--quiet", "--verbose"], capsys)
    assert code == 2
    assert "--verbose" in err[0]
    assert any("tried primary" in line for line in err[1:]), err


def test_valid_values_that_looked_wrong_are_accepted(tmp_path: Path) -> None:
    """``hole_pieces = 24`` stays the integer 24; a UTF-8 byte-order mark is skipped."""
    path = tmp_path / "case.toml"
    body = with_table(TRACTION, "environment", "hole_pieces = 24")
    path.write_bytes(b"\xef\xbb\xbf" + body.encode())
    sc = scenario.load(path)
    assert sc.environment is not None and sc.environment.hole_pieces == 24
    assert isinstance(sc.environment.hole_pieces, int)
    assert scenario.from_dict(sc.to_dict()).environment.hole_pieces == 24


def test_every_shipped_scenario_is_within_the_limits() -> None:
    from softsim import pipeline
    from softsim.checks import geometry

    for path in scenario.shipped():
        sc = scenario.load(path)
        if sc.plan.kind == "replay":  # a recording, no plan: its limits are the file's
            continue
        geometry.check(sc, pipeline.from_scenario(sc))


@pytest.mark.slow
def test_the_enclosure_the_refusal_asks_for_holds_the_run(tmp_path: Path) -> None:
    """Without its pipe the traction path runs through the default 0.1 m enclosure; at the size
    the refusal names, the same plan runs without touching the NESF."""
    import re

    from softsim import pipeline
    from softsim.checks.geometry import ConsistencyError

    body = TRACTION.replace("pipe_inner_radius = 0.030", "pipe = false")
    with pytest.raises(ConsistencyError) as err:
        pipeline.prepare(scenario.from_dict(tomllib.loads(body)))
    size = re.search(r"enclosure_size at least \[([^\]]*)\]", str(err.value)).group(1)
    fixed = body.replace("pipe = false", f"pipe = false\nenclosure_size = [{size}]")
    _, report = pipeline.run_scenario(scenario.from_dict(tomllib.loads(fixed)), progress=False)
    assert report["status"] == "completed"
    assert report["nesf_contacts"] == 0 and report["floor_contacts"] == 0


def test_allow_collisions_opts_out(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The 20 mm hole runs when the scenario asks for the collision on purpose."""
    path = tmp_path / "case.toml"
    body = TRACTION.replace("hole_diameter = 0.030", "hole_diameter = 0.020")
    path.write_text(with_table(body, "run", "allow_collisions = true\npreroll = 0.0"))
    code, err = run_cli(
        ["run", str(path), "--out", str(tmp_path / "out"), "--quiet", "--duration", "0.05"], capsys
    )
    assert code in (0, 1), err
    assert (tmp_path / "out" / "report.json").exists()
