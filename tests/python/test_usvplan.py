"""The Python module: same results as the CLI, arrays of the documented shapes, errors as exceptions."""
import json
import subprocess
import threading

import numpy as np
import pytest

import usvplan


def run_cli(cli, *args):
    out = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, check=False)
    return out


def open_water(name, bounds, start, goal, current, speed=5.0):
    """A scenario dict (format 1): open water with a uniform current, the goal's tolerance 5 m."""
    return {
        "format": 1, "name": name, "bounds": bounds,
        "start": {"position": start, "heading": 0.0},
        "goal": {"position": goal, "tolerance": 5.0},
        "vessel": {"speed": speed, "max_yaw_rate": 0.5, "max_accel": 1.0, "max_yaw_accel": 1.0, "radius": 1.0},
        "current": {"uniform": current},
    }


def test_version_is_the_clis(cli):
    # One version (project() in CMakeLists.txt): the module reports what `usvplan --version` does.
    first = run_cli(cli, "--version").stdout.splitlines()[0]
    assert first == f"usvplan {usvplan.__version__}"
    assert all(part.isdigit() for part in usvplan.__version__.split(".")) and usvplan.__version__.count(".") == 2


def test_load_scenario_reads_scene1(scenes):
    s = usvplan.load_scenario(str(scenes / "scene1-currents.yaml"))
    assert s.name == "scene1-currents"
    assert len(s.islands) == 14
    assert s.start == (-430.0, -346.0)
    assert s.islands[0].shape[1] == 2 and s.islands[0].dtype == np.float64


def test_bad_file_raises_value_error_with_key_path(tmp_path, scenes):
    text = (scenes / "scene2-ships.yaml").read_text().replace("speed: 10.0", "speed: -1.0", 1)
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(ValueError, match=r"vessel\.speed"):
        usvplan.load_scenario(str(bad))


def test_from_dict_validates_like_the_loader():
    d = open_water("tiny", [[0, 0], [100, 100]], [10, 10], [90, 90], [1.0, 0.0])
    s = usvplan.Scenario.from_dict(d)
    assert s.name == "tiny"
    np.testing.assert_allclose(s.current(np.array([50.0]), np.array([50.0])), [[1.0, 0.0]])
    d["ships"] = [{"name": "A", "radius": 2.0, "start": [0, 0]}]
    with pytest.raises(ValueError, match=r"ships\[0\]"):
        usvplan.Scenario.from_dict(d)


def test_current_is_vectorised(scenes):
    s = usvplan.load_scenario(str(scenes / "scene1-currents.yaml"))
    x, y = np.meshgrid(np.linspace(-400, 400, 7), np.linspace(-300, 300, 5))
    c = s.current(x, y)
    assert c.shape == (5, 7, 2)
    assert c.dtype == np.float64
    single = s.current(np.array([x[2, 3]]), np.array([y[2, 3]]))
    np.testing.assert_array_equal(single[0], c[2, 3])
    assert np.all(np.isfinite(c)) and np.max(np.hypot(c[..., 0], c[..., 1])) > 0.1


@pytest.mark.parametrize("planner,extra", [("astar", []), ("coc-rrtstar", ["--iterations", "600"])])
def test_plan_equals_cli_json(cli, scenes, planner, extra):
    path = scenes / "scene1-currents.yaml"
    s = usvplan.load_scenario(str(path))
    iters = int(extra[1]) if extra else None
    r = usvplan.plan(s, planner=planner, seed=7, iterations=iters)
    out = run_cli(cli, "plan", path, "--planner", planner, "--seed", 7, *extra, "--json", "-")
    assert out.returncode == 0, out.stderr
    j = json.loads(out.stdout)
    assert r.feasible and j["feasible"]
    assert r.path.shape == (len(j["path"]), 2) and r.path.dtype == np.float64
    np.testing.assert_array_equal(r.path, np.array(j["path"]))
    assert r.path_length == j["path_length"]
    assert r.sailing_time == j["sailing_time"]
    assert r.iterations == j["iterations"]
    d = r.to_dict()
    assert d["path"] == j["path"] and d["planner"] == planner


def test_infeasible_plan_is_reported_not_raised():
    d = open_water("river", [[0, 0], [200, 100]], [10, 50], [190, 50], [-8.0, 0.0])
    r = usvplan.plan(usvplan.Scenario.from_dict(d), planner="astar-time")
    assert not r.feasible
    assert r.sailing_time == float("inf") or not np.isfinite(r.sailing_time)
    assert r.message


def test_unknown_planner_raises_value_error(scenes):
    s = usvplan.load_scenario(str(scenes / "scene1-currents.yaml"))
    with pytest.raises(ValueError, match="unknown global planner"):
        usvplan.plan(s, planner="dijkstra-magic")
    with pytest.raises(ValueError):
        usvplan.plan(s, planner="astar", start=(0.0, 0.0, 1.0))


def test_simulate_equals_cli_json(cli, scenes, tmp_path):
    path = scenes / "scene2-ships.yaml"
    s = usvplan.load_scenario(str(path))
    r = usvplan.simulate(s, global_planner="astar", local="none", seed=3)
    out = run_cli(cli, "simulate", path, "--global", "astar", "--local", "none", "--seed", 3, "--json", "-")
    j = json.loads(out.stdout)
    assert out.returncode == (0 if j["reached_goal"] else 1), out.stderr
    traj = r.trajectory
    assert traj.dtype.names == ("t", "x", "y", "heading", "u", "r")
    assert traj.shape == (len(j["trajectory"]),)
    np.testing.assert_array_equal(np.column_stack([traj[n] for n in traj.dtype.names]), np.array(j["trajectory"]))
    assert r.collisions == j["collisions"]
    assert r.reached_goal == j["reached_goal"]
    assert r.path_length == j["path_length"]
    assert isinstance(r.encounters, list) and all("ship" in e for e in r.encounters)
    assert [e["ship"] for e in r.encounters] == [e["ship"] for e in j["encounters"]]


def test_parallel_threads_give_the_same_results(scenes):
    s = usvplan.load_scenario(str(scenes / "scene1-currents.yaml"))
    seeds = [1, 2, 3, 4]
    sequential = [usvplan.plan(s, planner="coc-rrtstar", seed=k, iterations=400).path for k in seeds]
    parallel = [None] * 4

    def work(i):
        parallel[i] = usvplan.plan(s, planner="coc-rrtstar", seed=seeds[i], iterations=400).path

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(sequential, parallel):
        np.testing.assert_array_equal(a, b)
    assert not np.array_equal(sequential[0], sequential[1])


def test_leg_time_closed_form_and_asymmetry(scenes):
    d = open_water("u", [[0, 0], [1000, 1000]], [10, 10], [900, 10], [0.0, 6.0], speed=10.0)
    s = usvplan.Scenario.from_dict(d)
    assert usvplan.leg_time(s, (0, 0), (800, 0)) == pytest.approx(800 / 8.0, rel=1e-9)
    s1 = usvplan.load_scenario(str(scenes / "scene1-currents.yaml"))
    a, b = (-200.0, 100.0), (200.0, 100.0)
    assert abs(usvplan.leg_time(s1, a, b) - usvplan.leg_time(s1, b, a)) > 0.1


def test_help_reads_well():
    assert "seed" in usvplan.plan.__doc__ and "PlanResult" in usvplan.plan.__doc__
    assert "structured array" in usvplan.simulate.__doc__
    assert "coc-rrtstar" in usvplan.global_planners()


# ---------------------------------------------------------------- the staged simulator from Python

def test_a_python_local_planner_runs_through_the_same_stages_and_judge(scenes):
    s = usvplan.load_scenario(str(scenes / "scene2-ships.yaml"))
    seen = []

    def hold_course(obs):
        seen.append(obs)
        return obs["vessel"]["speed"], 0.0  # never turns: blind to the rules

    r = usvplan.simulate(s, global_planner="astar", local=hold_course, seed=1)
    assert len(seen) > 10
    first = seen[0]
    assert set(first) >= {"t", "dt", "own", "ships", "current", "lookahead", "goal", "path", "vessel"}
    assert len(first["ships"]) == len(s.ships)
    assert first["own"]["x"] == s.start[0] and first["own"]["y"] == s.start[1]
    assert first["path"].shape[1] == 2
    # The same judge: a vessel that never alters course gives way to nobody.
    d = r.to_dict()
    assert d["local"] == "hold_course"
    assert any(not e["compliant"] for e in r.encounters)
    # Every control step went through the callable (the trajectory has one more sample than steps).
    assert len(seen) == len(r.trajectory) - 1


def test_a_python_planner_that_returns_garbage_is_refused(scenes):
    s = usvplan.load_scenario(str(scenes / "scene2-ships.yaml"))
    with pytest.raises(ValueError, match="not finite"):
        usvplan.simulate(s, global_planner="astar", local=lambda obs: (float("nan"), 0.0))
    with pytest.raises(TypeError):
        usvplan.simulate(s, global_planner="astar", local=42)


def test_stepping_a_simulation_gives_the_same_result_as_simulate(scenes):
    s = usvplan.load_scenario(str(scenes / "scene2-ships.yaml"))
    sim = usvplan.Simulation(s, global_planner="astar", local="proposed", seed=3)
    times = []
    while not sim.done:
        sim.step()
        times.append(sim.time)
    stepped = sim.result().to_dict()
    whole = usvplan.simulate(s, global_planner="astar", local="proposed", seed=3).to_dict()
    for d in (stepped, whole):  # CPU times differ run to run; everything else must not
        for key in ("compute_time", "global_compute_time", "local_compute_time"):
            d.pop(key, None)
        d["first_plan"].pop("compute_time", None)
    assert stepped == whole
    assert times == sorted(times) and len(times) == len(stepped["trajectory"]) - 1


def test_parameters_are_listed_with_their_owner_and_settable_by_name(scenes):
    params = {p["name"]: p for p in usvplan.parameters()}
    assert params["heading_weight"]["group"] == "dwa" and params["heading_weight"]["default"] == 0.08
    assert params["rrt_iterations"]["type"] == "count"
    s = usvplan.load_scenario(str(scenes / "scene1-currents.yaml"))
    t = s.with_params({"current_gain": 0.6})
    assert t.params["current_gain"] == 0.6 and s.params["current_gain"] == 1.2
    with pytest.raises(ValueError, match="rrt_iterations"):
        s.with_params({"rrt_iterations": 2.5})


def test_a_mission_plan_gives_the_order_and_the_legs_as_the_cli_does(cli, scenes):
    path = scenes / "mission-scene1.yaml"
    s = usvplan.load_scenario(str(path))
    r = usvplan.plan(s, planner="astar-time", seed=1)
    out = run_cli(cli, "plan", path, "--planner", "astar-time", "--seed", 1, "--json", "-", "--no-timings")
    assert out.returncode == 0, out.stderr
    j = json.loads(out.stdout)
    assert r.mission["order"] == j["mission"]["order"]
    assert sorted(r.mission["order"]) == sorted(f"S{i}" for i in range(1, 11))
    legs = r.legs
    assert len(legs) == 11 and legs["from"][0] == "start" and legs["to"][-1] == "goal"
    np.testing.assert_array_equal(legs["sailing_time"], [l["sailing_time"] for l in j["mission"]["legs"]])
    # the voyage's sailing time is the legs' (dwells excluded); total_time adds the dwells
    assert abs(legs["sailing_time"].sum() - r.sailing_time) < 1e-9
    assert r.mission["total_time"] > r.sailing_time


def test_with_sensing_a_python_planner_sees_tracks_and_the_dict_reports_them(scenes, tmp_path):
    # docs/simulation.md, "Sensing": the planner is given the tracks, never the truth.
    text = (scenes / "scene2-ships.yaml").read_text() + (
        "sensing:\n"
        "  ais:   {interval: 10, latency: 1.0, position_sigma: 10, velocity_sigma: 0.3, dropout: 0.05}\n"
        "  radar: {range: 3000, sweep: 2.5, position_sigma: 15}\n"
        "  seed: 1\n")
    path = tmp_path / "scene2-sensing.yaml"
    path.write_text(text)
    s = usvplan.load_scenario(str(path))
    seen = []

    def hold_course(obs):
        seen.append(obs)
        return obs["vessel"]["speed"], 0.0

    r = usvplan.simulate(s, global_planner="astar", local=hold_course, seed=1)
    assert seen[0]["ships"] == []  # nothing measured yet at t = 0
    later = seen[100]
    assert len(later["ships"]) == 3
    plain = []
    usvplan.simulate(usvplan.load_scenario(str(scenes / "scene2-ships.yaml")), global_planner="astar",
                     local=lambda obs: plain.append(obs) or (obs["vessel"]["speed"], 0.0), seed=1)
    truth = {d["name"]: (d["x"], d["y"]) for d in plain[100]["ships"]}
    for d in later["ships"]:
        assert (d["x"], d["y"]) != truth[d["name"]]
        assert abs(d["x"] - truth[d["name"]][0]) < 60 and abs(d["y"] - truth[d["name"]][1]) < 60
    sensing = r.to_dict()["sensing"]
    assert [e["ship"] for e in sensing["ships"]] == ["TS1", "TS2", "TS3"]
    assert all(e["position_rmse"] > 0 for e in sensing["ships"])
    assert "sensing" not in usvplan.simulate(usvplan.load_scenario(str(scenes / "scene2-ships.yaml")),
                                             global_planner="astar", local="none", seed=1).to_dict()


def fleet_dict():
    """Two vessels sharing four targets in open water (docs/fleet.md); B is slower and has a goal."""
    return {
        "format": 1, "name": "py-fleet", "bounds": [[-300, -300], [300, 300]],
        "vessel": {"speed": 5.0, "radius": 2.0},
        "fleet": [
            {"name": "A", "start": {"position": [-250, -250], "heading": 0.7854}},
            {"name": "B", "start": {"position": [250, -250]}, "vessel": {"speed": 4.0},
             "goal": {"position": [250, 250], "tolerance": 8.0}},
        ],
        "mission": {"objective": "makespan", "targets": [
            {"name": "T1", "position": [-150, -100], "tolerance": 8.0},
            {"name": "T2", "position": [120, -160], "tolerance": 8.0, "dwell": 5.0},
            {"name": "T3", "position": [200, 60], "tolerance": 8.0},
            {"name": "T4", "position": [-180, 150], "tolerance": 8.0},
        ]},
    }


def test_a_fleet_plan_gives_every_vessel_as_arrays_as_the_cli_does(cli, tmp_path):
    path = tmp_path / "fleet.yaml"
    path.write_text(json.dumps(fleet_dict()))  # JSON is YAML
    s = usvplan.load_scenario(str(path))
    assert [v["name"] for v in s.fleet] == ["A", "B"] and s.fleet[0]["goal"] is None and s.fleet[1]["speed"] == 4.0
    r = usvplan.plan(s, planner="astar-time", seed=1)
    out = run_cli(cli, "plan", path, "--planner", "astar-time", "--seed", 1, "--json", "-", "--no-timings")
    assert out.returncode == 0, out.stderr
    j = json.loads(out.stdout)
    assert [v["order"] for v in r.fleet] == [v["order"] for v in j["fleet"]]
    assert sorted(sum((v["order"] for v in r.fleet), [])) == ["T1", "T2", "T3", "T4"]
    assert r.makespan == j["makespan"] and r.total_time == j["total_time"]
    v = r.vessels
    assert v.dtype.names == ("name", "sailing_time", "total_time", "path_length", "targets")
    assert list(v["name"]) == ["A", "B"] and v["targets"].sum() == 4
    assert r.makespan == v["total_time"].max()
    for k, vessel in enumerate(r.fleet):
        assert vessel["path"].shape == (len(j["fleet"][k]["path"]), 2)
        np.testing.assert_array_equal(vessel["path"], np.array(j["fleet"][k]["path"]))
    assert r.allocation["proven_optimal"] and r.allocation["method"] == "subset DP"


def test_a_fleet_run_gives_every_vessel_as_arrays_as_the_cli_does(cli, tmp_path):
    path = tmp_path / "fleet.yaml"
    path.write_text(json.dumps(fleet_dict()))
    s = usvplan.load_scenario(str(path))
    r = usvplan.simulate(s, global_planner="astar-time", local="proposed", seed=2)
    out = run_cli(cli, "simulate", path, "--global", "astar-time", "--local", "proposed", "--seed", 2, "--json", "-",
                  "--no-timings")
    j = json.loads(out.stdout)
    assert out.returncode == (0 if j["reached_goal"] else 1), out.stderr
    assert r.reached_goal == j["reached_goal"] and r.collisions == j["collisions"]
    assert r.makespan == j["makespan"]
    v = r.vessels
    assert list(v["name"]) == ["A", "B"]
    assert list(v["collisions"]) == [f["collisions"] for f in j["fleet"]]
    assert v["targets_reached"].sum() == 4
    for k, vessel in enumerate(r.fleet):
        traj = vessel["trajectory"]
        assert traj.dtype.names == ("t", "x", "y", "heading", "u", "r")
        np.testing.assert_array_equal(np.column_stack([traj[n] for n in traj.dtype.names]), np.array(j["fleet"][k]["trajectory"]))
    # each vessel sees the other as a ship: its encounters name it
    assert {(e["vessel"], e["ship"]) for e in r.encounters} >= {("A", "B"), ("B", "A")}
    with pytest.raises(ValueError, match="fleet"):
        usvplan.Simulation(s, global_planner="astar", local="none")
