"""Property: any scenario table gives a one-line error or a valid run, never a traceback.

Hypothesis draws scenario files key by key from values that are valid, at a boundary, out of
range, of the wrong type or far too large (issue 14, part 5), writes each as TOML and runs it
through :func:`softsim.cli.main` with a short ``--duration``, so a valid scenario runs for
milliseconds of simulated time. An exception escaping ``main`` fails the test, and so does a
Python warning raised on an error path (issue 17: the user sees it before the error line).
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import tempfile
import warnings
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from softsim import cli

BIG = 10**20

ARM = {
    "vertebrae_per_segment": [1, 3, 6, 10, 0, -2, 100_000, 2.5, "ten", True],
    "links_per_vertebra": [1, 2, 0, BIG],
    "outer_radius": [0.0125, 0.011, 0.014, 0.5, 0.0, -0.01, 1e300],
    "pitch_radius": [0.010, 0.006, 0.013],
    "theta_max_deg": [120.0, 60.0, 20.0, 0.0, 400.0],
    "disc_thickness": [0.003, 0.001, 0.03, 0.0],
    "segment_lengths": [[0.25, 0.25, 0.25], [0.3, 0.3], [], [0.25, -1.0], "long"],
    "backbone": [{"radius": 0.0015}, {"radius": 0.02}, {"youngs_modulus": -1.0}, 3],
}
ENVIRONMENT = {
    "hole_diameter": [0.030, 0.026, 0.020, 0.05, 0.0],
    "hole_tolerance": [5e-4, 1e-4, 1e-12],
    "hole_pieces": [24, 8, 7, 24.0, 100_000],
    "pipe_spacing": [0.02, 0.05, 1e-6],
    "pipe_pieces": [12, 6, 5, 100_000],
    "pipe_inner_radius": [0.030, 0.016, 0.01],
    "obstacles": [
        [{"center": [0.1, 0.1, 0.3], "half_size": [0.01, 0.01, 0.01]}],
        [{"center": [0.0, 0.0, -0.2], "half_size": [0.02, 0.02, 0.02]}],
        [{"center": [0.0, 0.0], "half_size": [0.01, 0.01, 0.01]}],
    ],
}
TARGETS = {
    "kind": ["targets"],
    "targets": [
        [[0.4, 0.3, 0.4]],
        [[0.4, 0.3, 0.4], [0.3, 0.1, 0.5]],
        [[2.0, 0.0, 0.0]],
        [],
        [[0.4, 0.3, 1e308]],
    ],
    "move_time": [2.0, 0.5, 0.0, -1.0],
    "settle_time": [0.5, 0.0, 600.0],
}
LINE = {
    "kind": ["line"],
    "start": [[0.4, 0.3, 0.4], [0.0, 0.0, 0.1]],
    "end": [[0.4, 0.3, 0.3], [0.4, 0.3]],
    "samples": [5, 51, 1, 100_000_000],
}
TRACTION = {
    "kind": ["traction"],
    "method": ["head", "ftl", "clearance", "warp"],
    "du": [0.005, 0.01, 1e-5],
    "speed": [0.05, 0.2, 0.0],
    "path": [
        [{"straight": 0.1}, {"arc": {"radius": 0.35, "angle_deg": 60.0}}],
        [{"straight": 0.1}],
        [{"arc": {"radius": 0.05, "angle_deg": 170.0}}],
        [{"spiral": 1.0}],
        [],
    ],
}
RUN = {
    "preroll": [0.0, 0.05, -1.0],
    "record_rate": [50.0, 0.0],
    "duration": [0.05, 1e12, "long"],
    "allow_collisions": [True, False, "yes"],
}
EXPECT = {"tip_error_final_mm": [2.0, -1.0, "x"], "hole_clearance_min_mm": [0.5, 9.0]}


def value(options: list[Any]) -> st.SearchStrategy:
    """One of ``options``; the first (a valid value) weighted so that about half the scenarios
    are valid as a whole and run."""
    return st.one_of(st.just(options[0]), st.just(options[0]), st.sampled_from(options))


def table(choices: dict[str, list[Any]], required: tuple[str, ...] = ()) -> st.SearchStrategy:
    """A table with a random subset of ``choices``' keys (``required`` always), one value each."""
    keys = sorted(choices)
    return st.fixed_dictionaries(
        {k: value(choices[k]) for k in required},
        optional={k: value(choices[k]) for k in keys if k not in required},
    )


SCENARIOS = st.fixed_dictionaries(
    {
        "description": value(["generated", ""]),
        "plan": st.one_of(
            table(TARGETS, ("kind", "targets")),
            table(LINE, ("kind", "start", "end")),
            table(TRACTION, ("kind", "path")),
        ),
        "run": table(RUN),
    },
    optional={
        "arm": table(ARM),
        "environment": table(ENVIRONMENT),
        "expect": table(EXPECT),
        "name": value(["gen", "../../escape", ".hidden"]),
    },
)


def toml_value(value: object) -> str:
    """A TOML value (inline tables and arrays) from plain Python values."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    return "{ " + ", ".join(f"{k} = {toml_value(v)}" for k, v in value.items()) + " }"


def toml(data: dict[str, Any]) -> str:
    """A scenario file: top-level keys first, then one ``[table]`` per table."""
    lines = [f"{k} = {toml_value(v)}" for k, v in data.items() if not isinstance(v, dict)]
    for name, body in data.items():
        if isinstance(body, dict):
            lines.append(f"[{name}]")
            lines.extend(f"{k} = {toml_value(v)}" for k, v in body.items())
    return "\n".join(lines) + "\n"


EXAMPLES = settings(
    max_examples=40,
    deadline=30_000,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
"""Each property's examples: 40, the same every run (derandomised), up to 30 s each."""


@pytest.mark.slow
@EXAMPLES
@given(data=SCENARIOS)
def test_any_scenario_is_an_error_line_or_a_run(data: dict[str, Any]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "generated.toml"
        path.write_text(toml(data))
        out = Path(tmp) / "out"
        argv = ["run", str(path), "--out", str(out), "--quiet", "--duration", "0.05"]
        err = io.StringIO()
        with warnings.catch_warnings(record=True) as caught, contextlib.redirect_stderr(err):
            warnings.simplefilter("always")
            code = cli.main(argv)
        lines = [line for line in err.getvalue().splitlines() if line.strip()]
        if code == 2:
            assert not caught, [f"{w.category.__name__}: {w.message}" for w in caught]
            assert len(lines) == 1, lines
            assert lines[0].startswith("softsim run: error: "), lines
            assert len(lines[0]) < cli.MAX_LINE + 40 and "see --verbose" not in lines[0], lines
        else:
            assert code in (0, 1), (code, lines)
            assert (out / "report.json").is_file()


# ----------------------------------------------------------------------------------------------
# a user's controller (issue 20): whatever its code does, one line or a run


PLUGIN_SCENARIO = """\
description = "a user's controller drawn by the property test"
[arm]
vertebrae_per_segment = 3
[physics]
placement = "upright"
{physics}
[control]
controller = "{module}:C"
command_timeout = 0.05
{control}
[control.params]
{params}
[run]
preroll = 0.0
[plan]
kind = "targets"
targets = [[0.3, 0.2, 0.55]]
move_time = 0.1
settle_time = 0.05
start_hold = 0.0
"""

FAILURES = [
    "raise ValueError('v')",
    "raise KeyError('k')",
    "raise TypeError()",
    "raise ZeroDivisionError",
    "raise OSError(2, 'gone')",
    "raise AttributeError('a')",
    "raise ImportError('i')",
    "raise MemoryError",
    "raise RecursionError",
    "raise StopIteration",
    "raise GeneratorExit",
    "raise NotImplementedError",
    "assert False, 'no'",
    "sys.exit()",
    "sys.exit(0)",
    "sys.exit(1)",
    "sys.exit(3)",
    "sys.exit('text')",
    "pass",
]
"""What one part of the user's code does (``pass``: nothing wrong); ``command()`` may also
sleep past its wall-time limit (the limit is on each command, docs/scenarios.md)."""
RETURNS = [
    "Command(None, tendons)",
    "Command(None, tendons + 1e9)",
    "Command(None, tendons * 0 - 1e300)",
    "Command(None, tendons * np.nan)",
    "Command(None, tendons[:3])",
    "Command(None, ['a'] * tendons.size)",
    "Command(0.01, tendons)",
    "Command(None, tendons, tendon_rate=tendons * np.inf)",
    "None",
    "{'tendons': tendons}",
]
"""What ``command()`` returns."""
ATTRIBUTES = {
    "rate": ["50.0", "0", "-1.0", "float('nan')", "'fast'", "1e9", "None"],
    "needs_measurement": ["False", "True", "1", "'yes'"],
    "name": ["'plug'", "''", "3", "None"],
}
PARAMS = ["", "gain = 2.0", 'gain = "fast"', "gain = true", "gain = [1, 2]", "bogus = 1"]
CONTROL = ["", 'sensing = "tip"', "sensor_noise = 0.001", 'sensing = "tendons"']
PHYSICS = ["", 'actuator = "tension"']

_PLUGINS = iter(range(10**9))


def plugin_module(parts: dict[str, str], attrs: dict[str, str], returns: str, tick: int) -> str:
    """A user's controller whose ``parts`` (import, init, prepare, command) run the given code;
    ``command()`` fails only from control tick ``tick`` on."""
    lines = [
        "import sys",
        "import time",
        "import numpy as np",
        "from softsim.control import Command",
    ]
    lines += [parts["import"], "", "class C:"]
    lines += [f"    {k} = {v}" for k, v in attrs.items()]
    lines += [
        "    def __init__(self, gain=1.0, rate=50.0):",
        "        self.gain, self.ticks = gain, 0",
        f"        {parts['init']}",
        "    def prepare(self, scene, plan):",
        "        self.scene = scene",
        f"        {parts['prepare']}",
        "    def command(self, t, measurement):",
        "        tendons = self.scene.rest_lengths * self.gain",
        "        self.ticks += 1",
        f"        if self.ticks > {tick}:",
        f"            {parts['command']}",
        f"        return {returns}",
    ]
    return "\n".join(lines) + "\n"


PLUGINS = st.fixed_dictionaries(
    {
        "parts": st.fixed_dictionaries(
            {
                part: st.one_of(
                    st.just("pass"),
                    st.just("pass"),
                    st.sampled_from(FAILURES + (["time.sleep(5)"] if part == "command" else [])),
                )
                for part in ("import", "init", "prepare", "command")
            }
        ),
        "attrs": st.fixed_dictionaries({k: value(v) for k, v in ATTRIBUTES.items()}),
        "returns": value(RETURNS),
        "tick": st.sampled_from([0, 1, 3]),
        "params": value(PARAMS),
        "control": value(CONTROL),
        "physics": value(PHYSICS),
    }
)


@pytest.mark.slow
@EXAMPLES
@given(data=PLUGINS)
def test_any_user_controller_is_an_error_line_or_a_run(data: dict[str, Any]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        module = f"drawn_plugin_{next(_PLUGINS)}"
        code = plugin_module(data["parts"], data["attrs"], data["returns"], data["tick"])
        (Path(tmp) / f"{module}.py").write_text(code)
        path = Path(tmp) / "plugin.toml"
        path.write_text(
            PLUGIN_SCENARIO.format(
                module=module,
                params=data["params"],
                control=data["control"],
                physics=data["physics"],
            )
        )
        out = Path(tmp) / "out"
        argv = ["run", str(path), "--out", str(out), "--quiet", "--duration", "0.1"]
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            exit_code = cli.main(argv)
        lines = [line for line in err.getvalue().splitlines() if line.strip()]
        if exit_code == 2:
            assert len(lines) == 1, lines
            assert lines[0].startswith("softsim run: error: "), lines
            assert "controller" in lines[0] or "[control" in lines[0], lines
            assert not (out / "report.json").exists()
        else:
            assert exit_code in (0, 1), (exit_code, lines, code)
            assert (out / "report.json").is_file()
            assert len(lines) <= 1 and all("warning" in line for line in lines), lines
