"""Shortened versions of every shipped scenario run and meet their marks; runs are deterministic.

The shortened runs keep each scenario's arm, environment, gravity and plan shape and only make the
motions quicker and the holds shorter (1 s of settling), so the marks of the issue still apply:
tip within 1 mm of every paper target, within 2 mm at the end of the line and the arc, and the
pipe crossing completed with the tip within 2 mm, no more than 0.5 mm penetration and no contact
with the hole rim.
"""

from __future__ import annotations

import json
from pathlib import Path

import mujoco
import numpy as np
import pytest

from softsim import cli, metrics, scenario
from softsim.control import make
from softsim.errors import InputError
from softsim.pipeline import build_scene, run_replay, run_scenario
from softsim.plan import point_to_point
from softsim.sim import run
from softsim.trajectory import Trajectory

SHORTER = {
    "paper_targets": {"plan": {"move_time": 1.2, "settle_time": 1.0}, "run": {"preroll": 0.5}},
    "straight_line": {
        "plan": {
            "samples": 21,
            "approach_time": 1.2,
            "hold_time": 0.3,
            "duration": 2.0,
            "settle_time": 1.0,
        },
        "run": {"preroll": 0.5},
    },
    "curved_arc": {
        "plan": {
            "samples": 21,
            "approach_time": 1.2,
            "hold_time": 0.3,
            "duration": 2.0,
            "settle_time": 1.0,
        },
        "run": {"preroll": 0.5},
    },
    "pipe_crossing": {
        "plan": {"speed": 0.1, "du": 0.01, "settle_time": 1.0},
        "run": {"preroll": 0.5},
    },
    "pipe_crossing_horizontal": {
        "plan": {"speed": 0.1, "du": 0.01, "settle_time": 1.0},
        "run": {"preroll": 0.5},
    },
    "ftdcr_v4_val": {"plan": {"max_samples": 30}},
}


def shortened(name: str) -> scenario.Scenario:
    return scenario.load(name).replace(**SHORTER[name])


def test_every_shipped_scenario_has_a_shortened_version() -> None:
    assert {p.stem for p in scenario.shipped()} == set(SHORTER)


@pytest.fixture(scope="module")
def reports() -> dict[str, tuple]:
    out = {}
    for name in SHORTER:
        sc = shortened(name)
        if sc.plan.kind == "replay":
            out[name] = run_replay(sc)
        else:
            out[name] = run_scenario(sc, progress=False)
    return out


def test_the_shortened_replay_runs_and_scores_its_samples(reports) -> None:
    result, rep = reports["ftdcr_v4_val"]
    assert rep["status"] == "completed" and rep["samples"] == 30 == len(result.labels)
    assert 0.0 < rep["tip_rmse_mm"] < rep["tip_rmse_still_mm"]


@pytest.mark.parametrize("name", ["paper_targets", "straight_line", "curved_arc", "pipe_crossing"])
def test_shortened_scenario_meets_its_marks(reports, name: str) -> None:
    _, rep = reports[name]
    assert rep["status"] == "completed"
    assert rep["expectations"], "the shipped scenario sets its marks in [expect]"
    missed = [e for e in rep["expectations"] if not e["ok"]]
    assert not missed, missed
    assert rep["passed"]


@pytest.mark.slow  # the shortened runs above check the same marks quickly
@pytest.mark.parametrize("name", ["paper_targets", "straight_line", "curved_arc", "pipe_crossing"])
def test_full_shipped_scenario_meets_the_issue_targets(name: str) -> None:
    """The shipped files as they are (a few seconds each at the model's 10 ms step)."""
    _, rep = run_scenario(scenario.load(name), progress=False)
    assert rep["status"] == "completed"
    assert rep["passed"], [e for e in rep["expectations"] if not e["ok"]]
    limit = 1.0 if name == "paper_targets" else 2.0
    assert rep["tip_error_final_mm"] <= limit
    if name == "pipe_crossing":
        assert rep["nesf_penetration_max_mm"] <= 0.5
        assert rep["hole_rim_contacts"] == 0


def test_paper_targets_each_target_within_1_mm(reports) -> None:
    traj, rep = reports["paper_targets"]
    at = rep["tip_error_at_targets_mm"]
    assert len(at) == 3
    assert max(at) <= 1.0
    # the targets are recorded in the hole frame: base frame shifted by -L_tot along z
    np.testing.assert_allclose(
        traj.targets, np.array([[0.4, 0.3, 0.4], [0.4, 0.3, 0.3], [0.4, 0.3, 0.2]]) - [0, 0, 0.75]
    )


def test_pipe_crossing_passes_the_hole_without_touching_its_rim(reports) -> None:
    traj, rep = reports["pipe_crossing"]
    assert rep["hole_rim_contacts"] == 0
    assert rep["nesf_penetration_max_mm"] <= 0.5
    assert rep["hole_clearance_min_mm"] > 0.0
    # the run reached the end of the path: state D, tip at the inspection point
    assert traj.state[-1] == "D"
    assert np.linalg.norm(traj.tip_position[-1] - traj.targets[-1]) < 0.002
    assert traj.insertion[-1] == pytest.approx(traj.insertion_reference[-1], abs=0.002)


def test_horizontal_crossing_runs_to_the_end(reports) -> None:
    """Gravity across the insertion axis: the run reaches the inspection point (state D) and
    passes the hole off its rim. Measured on the shortened run: tip 0.023 mm from the inspection
    point, clearance 1.62 mm at the hole (of at most 2.5 mm: hole radius - outer radius, a centred
    arm), no contact; held at about twice (half for the clearance)."""
    traj, rep = reports["pipe_crossing_horizontal"]
    assert rep["status"] == "completed"
    assert traj.time[-1] == pytest.approx(traj.checkpoint_time[-1], abs=0.03)
    assert traj.state[-1] == "D"
    assert rep["tip_error_final_mm"] <= 0.05
    assert 0.8 <= rep["hole_clearance_min_mm"] <= 2.5
    assert rep["nesf_contacts"] == 0 and rep["hole_rim_contacts"] == 0
    assert rep["nesf_penetration_max_mm"] == 0.0


def test_recorded_frames_and_planned_backbone_agree_with_the_kinematics(reports) -> None:
    traj, _ = reports["straight_line"]
    # the planned backbone starts at the base, L_tot behind the hole, and ends at the planned tip
    np.testing.assert_allclose(
        traj.backbone_planned[:, 0], [[0.0, 0.0, -0.75]] * traj.n_samples, atol=1e-12
    )
    assert traj.backbone_arclength[0] == pytest.approx(0.0)
    assert traj.backbone_arclength[-1] == pytest.approx(0.75)
    # the line's reference: the tip reference lies on the path polyline throughout the motion
    d, _ = metrics.point_polyline_distance(
        traj.tip_reference[traj.time > 1.5 + 0.3], traj.path_points
    )
    assert d.max() < 1e-4


def test_runs_are_deterministic() -> None:
    sc = shortened("pipe_crossing").replace(run={"duration": 1.5})
    a, ra = run_scenario(sc, progress=False)
    b, rb = run_scenario(sc, progress=False)
    for name in ("time", "tip_position", "qpos", "tendon_tension", "contact_time"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    for key in ("tip_error_rms_mm", "shape_error_max_mm", "tendon_tension_max_N"):
        assert ra[key] == rb[key]


def test_open_loop_undershoots_where_closed_loop_meets_the_target() -> None:
    """The continuous CC map asks for longer tendons than the disc chain needs (chords are shorter
    than arcs), so the open-loop arm is slack and sags under gravity."""
    sc = shortened("paper_targets").replace(plan={"targets": [[0.4, 0.3, 0.4]]})
    _, open_rep = run_scenario(sc, controller="open_loop", progress=False)
    _, closed_rep = run_scenario(sc, controller="closed_loop", progress=False)
    assert closed_rep["tip_error_final_mm"] <= 1.0
    assert open_rep["tip_error_final_mm"] > 5.0 * max(closed_rep["tip_error_final_mm"], 1.0)


def test_instability_stops_the_run_with_time_and_cause() -> None:
    sc = scenario.load("paper_targets")
    scene = build_scene(sc)
    # an explicit integrator and discs with a thousandth of their inertia: the stiff chain's
    # fastest mode is then far beyond what a 4 ms step can follow
    scene.model.opt.integrator = mujoco.mjtIntegrator.mjINT_RK4
    scene.model.body_inertia[:] *= 1e-3
    plan = point_to_point([[0.4, 0.3, 0.4]], sc.arm, 1.0, 0.5)
    traj = run(scene, plan, make("closed_loop", None, 100.0), progress=False, preroll=0.0)
    assert traj.status.startswith("unstable: ")
    stop = traj.meta["stop_time"]
    assert 0.0 < stop < plan.end_time
    assert traj.meta["stop_reason"] in traj.status
    assert np.all(np.isfinite(traj.tip_position))
    assert traj.time[-1] == pytest.approx(stop)


def test_record_rate_is_honoured() -> None:
    # 25 Hz = every second tick of the 50 Hz control; the run's end is always recorded
    sc = shortened("paper_targets").replace(run={"duration": 0.48, "record_rate": 25.0})
    traj, _ = run_scenario(sc, progress=False)
    assert traj.meta["control_rate"] == pytest.approx(50.0)
    assert np.diff(traj.time) == pytest.approx(np.full(traj.n_samples - 1, 0.04))
    assert traj.time[-1] == pytest.approx(0.48)


def write_scenario(tmp_path, extra: str = "") -> str:
    path = tmp_path / "tiny.toml"
    path.write_text(
        'description = "one short move"\n'
        '[physics]\nplacement = "upright"\n'
        "[run]\npreroll = 0.2\n"
        '[plan]\nkind = "targets"\ntargets = [[0.2, 0.1, 0.6]]\nmove_time = 0.6\n'
        "settle_time = 0.6\n" + extra
    )
    return str(path)


def test_cli_run_writes_report_trajectory_and_csv(tmp_path, capsys) -> None:
    out = tmp_path / "out"
    code = cli.main(
        [
            "run",
            write_scenario(tmp_path, "[expect]\ntip_error_final_mm = 1.0\n"),
            "--out",
            str(out),
            "--quiet",
        ]
    )
    assert code == 0
    report = json.loads((out / "report.json").read_text())
    for key in (
        "status",
        "tip_error_final_mm",
        "tip_error_rms_mm",
        "tip_error_max_mm",
        "shape_error_max_mm",
        "hole_clearance_min_mm",
        "nesf_contacts",
        "nesf_penetration_max_mm",
        "realtime_factor",
        "plan_time_s",
    ):
        assert key in report
    assert report["status"] == "completed"
    lines = (out / "timeseries.csv").read_text().splitlines()
    assert lines[0].startswith("time_s,tip_x_m")
    traj = Trajectory.load(out / "trajectory.npz")
    assert len(lines) == traj.n_samples + 1
    assert traj.meta["scenario"]["plan"]["kind"] == "targets"
    assert sorted(p.name for p in out.iterdir()) == [
        "report.json",
        "timeseries.csv",
        "trajectory.npz",
    ]


def test_cli_run_fails_on_a_missed_mark_and_on_bad_input(tmp_path, capsys) -> None:
    out = tmp_path / "out"
    strict = write_scenario(tmp_path, "[expect]\ntip_error_rms_mm = 0.0\n")
    assert cli.main(["run", strict, "--out", str(out), "--quiet"]) == 1
    assert json.loads((out / "report.json").read_text())["passed"] is False
    assert cli.main(["run", strict, "--out", str(out), "--duration", "-1", "--quiet"]) == 2
    assert "--duration" in capsys.readouterr().err
    assert cli.main(["run", "no_such_scenario", "--quiet"]) == 2


def test_cli_duration_shortens_the_run(tmp_path) -> None:
    out = tmp_path / "out"
    cli.main(["run", write_scenario(tmp_path), "--out", str(out), "--duration", "0.3", "--quiet"])
    report = json.loads((out / "report.json").read_text())
    assert report["sim_time_s"] == pytest.approx(0.3, abs=0.011)


def test_cli_run_says_when_a_rate_is_rounded(tmp_path, capsys) -> None:
    """30 Hz at the 10 ms step is 3.33 steps a tick: the run ticks every 3 steps (33.33 Hz) and
    says so; 20 Hz of records at 30 ms ticks is a sample every 2 ticks (16.67 Hz)."""
    extra = "[control]\nrate = 30.0\n"
    path = write_scenario(tmp_path, extra)
    text = Path(path).read_text().replace("[run]\n", "[run]\nrecord_rate = 20.0\n")
    Path(path).write_text(text)
    out = tmp_path / "out"
    cli.main(["run", path, "--out", str(out), "--quiet", "--duration", "0.3"])
    err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert err == [
        "softsim run: warning: the control rate of 30 Hz ran at 33.3333 Hz: a whole number (3) of "
        "physics steps of 10 ms per tick",
        "softsim run: warning: the record rate of 20 Hz ran at 16.6667 Hz: a whole number (2) of "
        "control ticks per sample",
    ]
    meta = Trajectory.load(out / "trajectory.npz").meta
    assert meta["control_rate"] == pytest.approx(1.0 / 0.03)
    assert meta["control_rate_requested"] == 30.0
    # rates that divide evenly say nothing
    cli.main(["run", write_scenario(tmp_path), "--out", str(out), "--quiet", "--duration", "0.1"])
    assert capsys.readouterr().err.strip() == ""


def test_cli_list_shows_every_scenario(capsys) -> None:
    assert cli.main(["list"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == len(scenario.shipped())
    assert any(line.startswith("pipe_crossing ") for line in lines)


def test_the_control_table_reaches_the_controller(tmp_path) -> None:
    """Every gain of [control] and its rate arrive in the controller the pipeline makes."""
    from softsim import pipeline
    from softsim.control import Gains

    gains = {"tip_gain": 3.5, "shape_gain": 1.25, "entry_gain": 6.0, "pretension": 0.5}
    sc = scenario.load(write_scenario(tmp_path)).replace(control={**gains, "rate": 80.0})
    assert pipeline.gains_for(sc) == Gains(**gains)
    ctrl = pipeline.controller_for(sc)
    assert (ctrl.name, ctrl.gains, ctrl.rate) == ("closed_loop", Gains(**gains), 80.0)
    assert pipeline.controller_for(sc, "open_loop").name == "open_loop"


def test_expectations_hold_upper_and_lower_bounds() -> None:
    from softsim.pipeline import check_expectations

    report = {"tip_error_final_mm": 0.4, "hole_clearance_min_mm": 1.5, "hole_rim_contacts": None}
    marks = {"tip_error_final_mm": 0.5, "hole_clearance_min_mm": 2.0, "hole_rim_contacts": 0}
    got = {e["key"]: (e["bound"], e["ok"]) for e in check_expectations(report, marks)}
    assert got == {
        "tip_error_final_mm": ("max", True),
        "hole_clearance_min_mm": ("min", False),
        "hole_rim_contacts": ("max", False),  # a missing metric does not meet its mark
    }


def test_the_spec_hook_runs_before_compiling_and_the_payload_stays_unknown() -> None:
    """``spec_hook`` edits the spec before it is compiled; a perturbation's payload adds mass to
    the simulated arm while the scene's mass model (what the controllers see) stays nominal."""
    from softsim.pipeline import build_scene
    from softsim.sim import perturb

    sc = scenario.load("paper_targets")
    nominal = build_scene(sc)
    probe = build_scene(sc, spec_hook=lambda spec: spec.worldbody.add_body(name="probe"))
    assert mujoco.mj_name2id(probe.model, mujoco.mjtObj.mjOBJ_BODY, "probe") >= 0
    pert = perturb.Perturbation(tip_payload=0.05)
    scene = build_scene(sc, spec_hook=lambda spec: perturb.add_to_spec(spec, pert))
    perturb.apply_to_model(scene, pert)
    added = scene.model.body_mass.sum() - nominal.model.body_mass.sum()
    assert added == pytest.approx(0.05)
    np.testing.assert_allclose(scene.masses.mass, nominal.masses.mass, rtol=1e-12)
    np.testing.assert_allclose(scene.masses.arclength, nominal.masses.arclength, atol=1e-12)
    assert scene.carried_mass == pytest.approx(nominal.carried_mass, rel=1e-12)


def test_the_runner_takes_a_controller_object_not_a_name() -> None:
    """One way to make a controller: a name given to the runner is refused with how to make one
    (``make`` or ``pipeline.controller_for``), before anything is stepped."""
    sc = scenario.load("paper_targets")
    plan = point_to_point([[0.4, 0.3, 0.4]], sc.arm, 0.2, 0.1)
    with pytest.raises(InputError, match=r"controller: expected a Controller object.*make\("):
        run(build_scene(sc), plan, "closed_loop", progress=False)


def test_scenes_are_built_with_only_what_the_scenario_uses() -> None:
    """A free-space scenario's scene has neither the NESF (no body, no mesh asset, no metadata
    text of it) nor the insertion slide; the pipe crossing's has both and the home keyframe.
    Nothing is built to be deleted, so nothing of an environment is left behind."""
    free = build_scene(scenario.load("paper_targets")).model
    full = build_scene(scenario.load("pipe_crossing")).model
    for m, has in ((free, False), (full, True)):
        assert (mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "nesf") >= 0) is has
        assert (mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "insertion") >= 0) is has
        assert (mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "insertion") >= 0) is has
        assert (m.nkey == 1) is has
    assert free.nmesh == 0
    texts = [mujoco.mj_id2name(free, mujoco.mjtObj.mjOBJ_TEXT, i) for i in range(free.ntext)]
    assert "softsim_nesf" not in texts, texts
    # the free arm is the full scene's arm less its slide: one dof and one actuator fewer
    assert (free.nv, free.nu) == (full.nv - 1, full.nu - 1)


def test_a_run_that_reaches_the_floor_says_so() -> None:
    """The pipe crossing without its pipe: its path runs through the default enclosure's walls
    (refused unless ``allow_collisions`` asks for it) and the arm reaches the scene's floor,
    which the report counts (arm-floor contact records, as MuJoCo made them); the shipped run,
    guided by its pipe, makes none."""
    sc = scenario.load("pipe_crossing")
    _, shipped = run_scenario(sc.replace(run={"duration": 1.0}), progress=False)
    assert shipped["floor_contacts"] == 0
    bare = sc.replace(environment={"pipe": False}, run={"allow_collisions": True})
    traj, rep = run_scenario(bare, progress=False)
    assert rep["floor_contacts"] == traj.meta["floor_contacts"] > 0
