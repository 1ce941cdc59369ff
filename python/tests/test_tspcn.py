"""The Python package: problems from arrays and files, every method, the options, results to and
from JSON (checked by ../shared/tools), progress, stopping (callback, flag, Ctrl-C), the GIL, errors
and the plot."""
import json
import math
import os
import random
import signal
import subprocess
import threading
import time

import pytest

import tspcn

SHARED = os.environ.get("TSPCN_SHARED_DIR",
                        os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared"))
MENNELL = os.path.join(SHARED, "benchmarks", "mennell")
TOOLS = os.path.join(SHARED, "tools")

SQUARE = [[0, 0], [10, 0], [10, 10], [0, 10], [5, 12], [12, 5]]


def verify(tool, *args):
    p = subprocess.run([os.path.join(TOOLS, tool), *args], capture_output=True, text=True)
    assert p.returncode == 0 and p.stdout.startswith("OK"), p.stdout + p.stderr


def check_points(result):
    """Each point lies in its target and the length is that of the points."""
    targets = result.problem.targets
    for i, p in zip(result.order, result.points):
        assert targets[i].contains(list(p), 1e-7), (i, p)
    legs = [math.dist(a, b) for a, b in zip(result.points, result.points[1:])]
    if not result.open:
        legs.append(math.dist(result.points[-1], result.points[0]))
    assert sum(legs) == pytest.approx(result.length, rel=1e-9, abs=1e-9)


def test_disks_from_lists_and_numpy_agree():
    np = pytest.importorskip("numpy")
    a = tspcn.disks(SQUARE, radii=1.0, depot=[5, 5])
    b = tspcn.disks(np.array(SQUARE, dtype=float), radii=np.full(len(SQUARE), 1.0), depot=(5, 5))
    ra = tspcn.solve(a, time_limit=0, max_iterations=50, seed=3)
    rb = tspcn.solve(b, time_limit=0, max_iterations=50, seed=3)
    assert ra.order == rb.order and ra.length == rb.length
    assert a.stop_count == len(SQUARE) and a.has_depot and a.closed and a.dimension == 2
    assert ra.order[0] == 0  # the depot
    check_points(ra)
    assert ra.points_array().shape == (len(SQUARE) + 1, 2)


def test_same_seed_and_budget_same_routes():
    problem = tspcn.disks([[math.cos(k) * k, math.sin(k) * k] for k in range(40)], radii=0.7)
    runs = [tspcn.solve(problem, time_limit=0, max_iterations=200, seed=5) for _ in range(2)]
    assert runs[0].order == runs[1].order and runs[0].length == runs[1].length
    assert runs[0].stop_reason == "iteration limit"
    assert runs[0].statistics["iterations"] == 200


def test_population_option():
    problem = tspcn.disks([[math.cos(k) * k, math.sin(k) * k] for k in range(40)], radii=0.7)
    # The others start once the first search stalls (250 iterations without a shorter tour).
    three = tspcn.solve(problem, time_limit=0, max_iterations=1500, seed=2, population=3)
    assert three.statistics["starts"] == 3 and three.statistics["iterations"] == 1500
    check_points(three)
    auto = tspcn.solve(problem, time_limit=0, max_iterations=1500, seed=2)
    assert auto.order == three.order and auto.length == three.length
    # Half of 150 iterations is too short to stall: one search, as population=1.
    short = tspcn.solve(problem, time_limit=0, max_iterations=150, seed=2, population=3)
    one = tspcn.solve(problem, time_limit=0, max_iterations=150, seed=2, population=1)
    assert short.statistics["starts"] == 1 and one.statistics["starts"] == 1
    assert short.order == one.order and short.length == one.length
    with pytest.raises(ValueError, match="one thread"):
        tspcn.solve(problem, population=3, threads=2)


def test_mennell_instance_checked_by_verify_solution(tmp_path):
    path = os.path.join(MENNELL, "kroD100.cetsp")
    problem = tspcn.read(path, radius=3.899)
    result = tspcn.solve(problem, time_limit=0, max_iterations=100, seed=1)
    out = tmp_path / "kroD100.json"
    result.save(out)
    verify("verify-solution", path, str(out), "--radius", "3.899")
    doc = json.loads(out.read_text())
    assert doc["length"] == pytest.approx(result.length)
    # ... and read back: the same tour, a start for another solve.
    loaded = tspcn.load(out, problem)
    assert loaded.order == result.order and loaded.length == pytest.approx(result.length)
    again = tspcn.solve(problem, time_limit=0, max_iterations=0, initial_routes=out)
    assert again.length <= result.length + 1e-9


def test_3d_and_open_path_written_as_routes(tmp_path):
    path = os.path.join(MENNELL, "team1_100.cetsp")
    problem = tspcn.read(path, three_d=True, open=True)
    assert not problem.closed and problem.dimension == 3
    result = tspcn.solve(problem, time_limit=0, max_iterations=30)
    assert result.open and len(result.points[0]) == 3
    check_points(result)
    problem_file, solution_file = tmp_path / "p.json", tmp_path / "s.json"
    problem_file.write_text(problem.to_json())
    result.save(solution_file)
    verify("verify-routes", str(problem_file), str(solution_file))


def test_problem_json_every_method(tmp_path):
    path = os.path.join(SHARED, "benchmarks", "problems", "paths", "team1_100_free_end.json")
    problem = tspcn.read(path)
    heuristic = tspcn.solve(problem, time_limit=0, max_iterations=20)
    out = tmp_path / "routes.json"
    heuristic.save(out)
    verify("verify-routes", path, str(out))
    assert json.loads(out.read_text())["routes"][0]["stops"]
    loaded = tspcn.load(out, problem)
    assert loaded.length == pytest.approx(heuristic.length, rel=1e-9)
    # The paper's methods refuse open paths, clearly.
    with pytest.raises(ValueError, match="open|path"):
        tspcn.solve(problem, method="two-phase", time_limit=5)


def test_small_instance_all_methods_agree_with_exact():
    problem = tspcn.disks([[0, 0], [6, 1], [7, 7], [1, 6], [3, 9]], radii=1.0)
    exact = tspcn.solve(problem, method="exact", time_limit=30)
    assert exact.status == "optimal" and exact.lower_bound is not None
    assert exact.lower_bound <= exact.length + 1e-9
    for method in ("heuristic", "two-phase", "cutting-plane", "t0"):
        r = tspcn.solve(problem, method=method, time_limit=30)
        check_points(r)
        assert r.length >= exact.lower_bound - 1e-6, method
        assert r.method == method


def test_exact_with_threads_proves_the_same_optimum():
    # 28 random disks: about a thousand nodes, their batches processed by two threads.
    rng = random.Random(3)
    problem = tspcn.disks([[rng.uniform(0, 30), rng.uniform(0, 30)] for _ in range(28)], radii=1.0)
    one = tspcn.solve(problem, method="exact", time_limit=60, max_iterations=1_000_000)
    two = tspcn.solve(problem, method="exact", time_limit=60, max_iterations=1_000_000, threads=2)
    assert one.status == two.status == "optimal"
    assert two.length == pytest.approx(one.length, rel=1e-6)
    check_points(two)
    # An option of another method is refused, not ignored.
    with pytest.raises(ValueError, match="--threads"):
        tspcn.solve(problem, method="two-phase", threads=2)
    with pytest.raises(ValueError, match="--formulation"):
        tspcn.solve(problem, formulation="linked")
    with pytest.raises(ValueError, match="--target-length"):
        tspcn.solve(problem, method="cutting-plane", target_length=10.0)
    with pytest.raises(ValueError, match="--max-iterations"):
        tspcn.solve(problem, method="t0", max_iterations=10)


def test_shapes_targets():
    targets = [tspcn.Target.polygon([[0, 0], [2, 0], [1, 2]]),
               tspcn.Target.disk([8, 0], 1.0),
               tspcn.Target.point([8, 8]),
               tspcn.Target.polygon([[0, 7], [2, 7], [2, 9], [0, 9]])]
    problem = tspcn.from_targets(targets, dimension=2)
    result = tspcn.solve(problem, method="exact", time_limit=30)
    assert result.status == "optimal"
    check_points(result)
    assert [t.type for t in problem.targets] == ["polygon", "disk", "point", "polygon"]


def test_progress_callback_and_stopping():
    problem = tspcn.read(os.path.join(MENNELL, "rat195.cetsp"), radius=2.0)
    seen = []

    def progress(p):
        seen.append(p)
        return len(seen) >= 2  # stop at the second report

    started = time.monotonic()
    r = tspcn.solve(problem, time_limit=60, on_progress=progress, progress_interval=0.2)
    assert time.monotonic() - started < 20
    assert len(seen) == 2 and seen[-1]["best_length"] > 0 and "iterations" in seen[-1]
    assert r.stop_reason == "interrupted"
    check_points(r)

    flag = tspcn.StopFlag()
    threading.Timer(0.5, flag.set).start()
    started = time.monotonic()
    r = tspcn.solve(problem, time_limit=60, stop=flag)
    assert time.monotonic() - started < 10 and r.stop_reason == "interrupted"
    assert flag.is_set()


def test_ctrl_c_returns_the_best_routes():
    problem = tspcn.read(os.path.join(MENNELL, "rat195.cetsp"), radius=2.0)
    # Python's own Ctrl-C handler, as in a terminal or notebook (a test runner may start the
    # process with SIGINT ignored).
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        started = time.monotonic()
        r = tspcn.solve(problem, time_limit=60)
        assert time.monotonic() - started < 10
    finally:
        signal.signal(signal.SIGINT, previous)
    assert r.stop_reason == "interrupted" and r.length > 0
    check_points(r)


def test_gil_released_while_solving():
    problem = tspcn.read(os.path.join(MENNELL, "rat195.cetsp"), radius=2.0)
    done = []
    worker = threading.Thread(target=lambda: done.append(tspcn.solve(problem, time_limit=1.5)))
    worker.start()
    time.sleep(0.2)
    ticks, until = 0, time.monotonic() + 0.5
    while time.monotonic() < until:
        ticks += 1
    assert worker.is_alive()  # the solve was running all along ...
    assert ticks > 1000       # ... and this thread ran Python meanwhile
    worker.join()
    assert done and done[0].length > 0


def test_errors_are_value_errors_naming_the_file(tmp_path):
    bad = tmp_path / "bad.cetsp"
    bad.write_text("1 2 0 1\n3 x 0 1\n")
    with pytest.raises(tspcn.InputError, match=r"bad\.cetsp.*2"):
        tspcn.read(bad)
    with pytest.raises(ValueError):
        tspcn.read(tmp_path / "missing.cetsp")
    problem = tspcn.disks(SQUARE, radii=1.0)
    with pytest.raises(ValueError, match="method"):
        tspcn.solve(problem, method="annealing")
    with pytest.raises(ValueError):
        tspcn.solve(problem, time_limit=-1)
    with pytest.raises(ValueError):
        tspcn.disks([[0, 0], [1, 1]], radii=[1.0])
    with pytest.raises(ValueError):
        tspcn.disks(SQUARE, radii=-1.0)
    with pytest.raises(ValueError, match="problem file"):
        tspcn.read(os.path.join(SHARED, "benchmarks", "problems", "paths",
                                "team1_100_free_end.json"), radius=2.0)


def test_plot_draws_targets_and_route():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    problem = tspcn.disks(SQUARE, radii=1.0, depot=[5, 5])
    result = tspcn.solve(problem, time_limit=0, max_iterations=10)
    ax = tspcn.plot(result)
    assert len(ax.patches) == len(SQUARE)  # one outline per disk
    route = ax.lines[-2]
    assert len(route.get_xdata()) == len(result.points) + 1  # closed back to the first point
    assert "length" in ax.get_title()


def test_svg_and_version(tmp_path):
    problem = tspcn.disks(SQUARE, radii=1.0)
    result = tspcn.solve(problem, time_limit=0, max_iterations=10)
    text = result.svg(tmp_path / "r.svg")
    assert text.startswith("<svg") or text.startswith("<?xml")
    assert (tmp_path / "r.svg").read_text() == text
    assert tspcn.__version__.count(".") == 2


def test_fleets_from_a_problem_file_and_from_a_benchmark_instance(tmp_path):
    path = os.path.join(SHARED, "benchmarks", "problems", "fleet", "kroD100_or10_k3_max.json")
    problem = tspcn.read(path)
    assert (problem.vehicles, problem.objective, problem.max_route_length) == (3, "max", None)
    result = tspcn.solve(problem, max_iterations=10, time_limit=0)
    assert 1 <= len(result.routes) <= 3
    assert result.objective == pytest.approx(max(result.route_lengths), rel=1e-12)
    assert result.lower_bound is not None and result.lower_bound <= result.objective
    out = tmp_path / "plan.json"
    result.save(out)
    verify("verify-routes", path, str(out))
    # A benchmark instance with a fleet: the problem it writes is what the plan is checked against.
    team = tspcn.read(os.path.join(MENNELL, "team1_100.cetsp"), vehicles=2, objective="sum",
                      max_route_length=240)
    plan = tspcn.solve(team, max_iterations=10, time_limit=0)
    assert all(length <= 240 for length in plan.route_lengths)
    assert plan.objective == pytest.approx(sum(plan.route_lengths), rel=1e-12)
    (tmp_path / "team.json").write_text(team.to_json())
    plan.save(tmp_path / "team.plan.json")
    verify("verify-routes", str(tmp_path / "team.json"), str(tmp_path / "team.plan.json"))
    with pytest.raises(tspcn.InputError):
        tspcn.read(path, vehicles=2)
    with pytest.raises(ValueError):
        tspcn.read(os.path.join(MENNELL, "team1_100.cetsp")).with_fleet(vehicles=0)
    # Without a common point: three cycles without a depot, three paths free at both ends.
    for kw in ({"no_depot": True}, {"no_depot": True, "open": True}):
        free = tspcn.read(os.path.join(MENNELL, "team1_100.cetsp"), vehicles=3, **kw)
        plan = tspcn.solve(free, max_iterations=10, time_limit=0)
        assert 1 <= len(plan.routes) <= 3 and plan.lower_bound <= plan.objective
        (tmp_path / "free.json").write_text(free.to_json())
        plan.save(tmp_path / "free.plan.json")
        verify("verify-routes", str(tmp_path / "free.json"), str(tmp_path / "free.plan.json"))
    # An impossible limit: status "infeasible", saying why.
    tight = tspcn.read(os.path.join(MENNELL, "team1_100.cetsp")).with_fleet(2, "sum", 1.0)
    bad = tspcn.solve(tight, max_iterations=2, time_limit=0)
    assert bad.status == "infeasible" and "even alone" in bad.infeasibility


def test_time_windows_from_a_problem_file(tmp_path):
    path = os.path.join(SHARED, "benchmarks", "problems", "windows", "uav_20_k1.json")
    problem = tspcn.read(path)
    assert problem.timed and not tspcn.read(os.path.join(MENNELL, "team1_100.cetsp")).timed
    result = tspcn.solve(problem, max_iterations=10, time_limit=0)
    assert result.status != "infeasible", result.infeasibility
    (begins,) = result.route_begins
    assert len(begins) == len(result.routes[0])
    assert begins[0] == 0.0 and all(b >= 0.0 for b in begins)
    out = tmp_path / "uav.json"
    result.save(out)
    verify("verify-routes", path, str(out))
    # A window the vehicle cannot reach in time: infeasible, the target named.
    late = tmp_path / "late.json"
    late.write_text(json.dumps({"dimension": 2, "depot": [0, 0], "targets": [
        {"type": "disk", "center": [100, 0], "radius": 1, "window": [0, 10]}]}))
    bad = tspcn.solve(tspcn.read(late), max_iterations=2, time_limit=0)
    assert bad.status == "infeasible" and "cannot be reached in time" in bad.infeasibility
