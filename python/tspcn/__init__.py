"""tspcn: shortest routes through disks, balls, cone caps and polygons (TSP with neighbourhoods).

Build a problem from arrays or read a file, solve it, and look at the result::

    import tspcn
    problem = tspcn.disks([[0, 0], [4, 0], [4, 3], [0, 3]], radii=0.5)
    result = tspcn.solve(problem, time_limit=1.0, seed=1)
    print(result.length, result.order)
    tspcn.plot(result)   # with matplotlib installed

Every option of the command line's ``tspcn solve`` is a keyword of :func:`solve`. The C++ core
runs without the GIL; Ctrl-C (also a notebook's interrupt) stops it and returns the best routes.
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

from . import _tspcn
from ._tspcn import InputError, StopFlag, Target

__all__ = [
    "InputError", "Problem", "Result", "StopFlag", "Target", "disks", "from_targets", "load",
    "plot", "read", "solve", "__version__",
]
__version__: str = _tspcn.__version__

PointLike = Sequence[float]


class Problem:
    """An immutable problem: the targets, the route (closed tour, or open path) and the dimension.

    Make one with :func:`read`, :func:`disks` or :func:`from_targets`.
    """

    def __init__(self, instance: "_tspcn.Instance", source: str = "", *,
                 problem: "Optional[_tspcn.Problem]" = None, radius: Optional[float] = None,
                 no_depot: bool = False) -> None:
        self._instance = instance
        # The problem-JSON numbering, for problem files and open routes (written as routes).
        if problem is None and not instance.closed:
            problem = _tspcn.problem_of(instance, source)
        self._problem = problem
        self.source = source
        self._radius = radius
        self._no_depot = no_depot

    @property
    def dimension(self) -> int:
        """2 or 3."""
        return self._problem.dimension if self._problem is not None else self._instance.dimension

    @property
    def closed(self) -> bool:
        """A closed tour (else an open path)."""
        return self._instance.closed

    @property
    def has_depot(self) -> bool:
        return self._instance.has_depot

    @property
    def stop_count(self) -> int:
        """Targets to visit (not counting a depot, start or end)."""
        return self._instance.stop_count

    @property
    def targets(self) -> List[Target]:
        """Every target, by instance id (a depot or start first)."""
        return self._instance.targets

    def __len__(self) -> int:
        return len(self._instance)

    def __repr__(self) -> str:
        kind = "closed tour" if self.closed else "open path"
        return (f"<tspcn.Problem {self._instance.name!r}: {self.stop_count} targets, "
                f"{self.dimension}D, {kind}{', depot' if self.has_depot else ''}>")

    @property
    def vehicles(self) -> int:
        """At most this many routes (1: a single route)."""
        return self._problem.vehicles if self._problem is not None else 1

    @property
    def objective(self) -> str:
        """"sum" (total length) or "max" (the longest route)."""
        return self._problem.objective if self._problem is not None else "sum"

    @property
    def timed(self) -> bool:
        """Whether the problem file has time windows or a horizon (then each route's stops get
        the time their service begins: :attr:`Result.route_begins`)."""
        return self._problem.timed if self._problem is not None else False

    @property
    def max_route_length(self) -> Optional[float]:
        """No route longer than this (None: no limit)."""
        return self._problem.max_route_length if self._problem is not None else None

    def with_fleet(self, vehicles: int = 1, objective: str = "sum",
                   max_route_length: Optional[float] = None) -> "Problem":
        """The same targets and route shared by a fleet (the command line's ``--vehicles``,
        ``--objective`` and ``--max-route-length``): a new Problem. Not for problem files, which
        give their fleet themselves."""
        if self._problem is not None and _tspcn.is_problem_json(self.source):
            raise InputError(f"{self.source}: a problem file gives its fleet itself")
        fleet = _tspcn.problem_of(self._instance, self.source, int(vehicles), objective,
                                  None if max_route_length is None else float(max_route_length))
        return Problem(self._instance, self.source, problem=fleet, radius=self._radius,
                       no_depot=self._no_depot)

    def to_json(self) -> str:
        """The problem JSON (../shared/formats/problem-json.md) of disks, balls and points, with
        the fleet."""
        return _tspcn.problem_json(self._instance, self._problem)


def read(path: Union[str, os.PathLike], *, radius: Optional[float] = None,
         no_depot: bool = False, three_d: bool = False, open: bool = False,
         start: Optional[PointLike] = None, end: Optional[PointLike] = None,
         vehicles: Optional[int] = None, objective: Optional[str] = None,
         max_route_length: Optional[float] = None) -> Problem:
    """Reads a Mennell ``.cetsp``, Behdani, native CSV or problem JSON file.

    The keywords are the command line's ``--radius``, ``--no-depot``, ``--3d``, ``--open``,
    ``--start``, ``--end``, ``--vehicles``, ``--objective`` and ``--max-route-length``; a problem
    JSON gives all of that itself, so they are an error with one. Raises :class:`InputError` (a
    ValueError) naming the file and line on any defect.
    """
    path = os.fspath(path)
    fleet = vehicles is not None or objective is not None or max_route_length is not None
    given = (radius is not None or no_depot or three_d or open or start is not None
             or end is not None or fleet)
    if _tspcn.is_problem_json(path):
        if given:
            raise InputError(f"{path}: radius, no_depot, three_d, open, start, end, vehicles, "
                             "objective and max_route_length are for the benchmark formats; a "
                             "problem file gives its targets, route, fleet and dimension itself")
        p = _tspcn.read_problem(path)
        return Problem(p.instance, path, problem=p)
    inst = _tspcn.read_instance(path, radius, no_depot, three_d, open,
                                None if start is None else list(start),
                                None if end is None else list(end))
    problem = Problem(inst, path, radius=radius, no_depot=no_depot)
    if fleet:
        problem = problem.with_fleet(1 if vehicles is None else vehicles, objective or "sum",
                                     max_route_length)
    return problem


def _rows(values: Any) -> List[List[float]]:
    """A list of coordinate rows from a list of sequences or a 2D NumPy array."""
    if hasattr(values, "tolist"):
        values = values.tolist()
    return [[float(c) for c in row] for row in values]


def disks(centers: Any, radii: Union[float, Sequence[float], Any] = 0.0, *,
          depot: Optional[PointLike] = None, three_d: Optional[bool] = None, open: bool = False,
          start: Optional[PointLike] = None, end: Optional[PointLike] = None,
          name: str = "python") -> Problem:
    """A problem of disks (2D) or balls (3D) from an n x 2 or n x 3 array of centres.

    ``radii``: one number for all or one per centre (0: a point). ``depot``: where a closed tour
    starts and ends. ``open``: an open path (from ``start`` when given, else from anywhere; to
    ``end`` when given, else anywhere; ``start`` or ``end`` make the route open by themselves).
    ``three_d`` defaults to whether the centres have three coordinates.
    """
    rows = _rows(centers)
    if not rows:
        raise ValueError("disks: no centres")
    width = {len(r) for r in rows}
    if width not in ({2}, {3}):
        raise ValueError("disks: every centre needs 2 or 3 coordinates, the same for all")
    dim = 3 if (three_d if three_d is not None else width == {3}) else 2
    if hasattr(radii, "tolist"):
        radii = radii.tolist()
    r = [float(radii)] * len(rows) if isinstance(radii, (int, float)) else [float(x) for x in radii]
    if len(r) != len(rows):
        raise ValueError(f"disks: {len(rows)} centres but {len(r)} radii")
    make = Target.ball if dim == 3 else Target.disk
    targets = [make(c if dim == 3 else c[:2], ri) for c, ri in zip(rows, r)]
    return from_targets(targets, dimension=dim, depot=depot, open=open, start=start, end=end,
                        name=name)


def from_targets(targets: Sequence[Target], *, dimension: int = 2,
                 depot: Optional[PointLike] = None, open: bool = False,
                 start: Optional[PointLike] = None, end: Optional[PointLike] = None,
                 name: str = "python") -> Problem:
    """A problem from :class:`Target` objects (``Target.disk``, ``ball``, ``point``, ``cone``,
    ``polygon``), with an optional depot (closed tour) or start and end (open path)."""
    is_open = open or start is not None or end is not None
    if depot is not None and is_open:
        raise ValueError("a depot is for a closed tour; an open path has a start and an end")
    all_targets: List[Target] = []
    if depot is not None:
        all_targets.append(Target.depot(list(depot)))
    if start is not None:
        all_targets.append(Target.start(list(start)))
    all_targets.extend(targets)
    if end is not None:
        all_targets.append(Target.end(list(end)))
    return Problem(_tspcn.Instance(all_targets, dimension, name, is_open), name)


@dataclass
class Result:
    """A solve's result: the routes, their points, the length, bounds, status and statistics."""

    problem: Problem
    order: List[int]                   #: instance ids in visiting order (a path for an open route)
    points: List[Tuple[float, ...]]    #: the point chosen in each target of ``order``
    length: float
    open: bool
    lower_bound: Optional[float]       #: a certified lower bound, when the method has one
    status: str                        #: "optimal" (proven), "feasible" or "infeasible"
    stop_reason: str                   #: "time limit", "iteration limit", "interrupted", ...
    method: str
    seed: int
    statistics: Dict[str, Any] = field(default_factory=dict)
    phases: List[Dict[str, Any]] = field(default_factory=list)
    _raw: Any = field(default=None, repr=False)

    @property
    def objective(self) -> float:
        """The objective: the total length, or the longest route's for "max"."""
        return self._raw.objective if self._raw is not None and self._raw.routes else self.length

    @property
    def routes(self) -> List[List[int]]:
        """Each route used as a list of instance ids (from the depot or start)."""
        if self._raw is None or not self._raw.routes:
            return [list(self.order)]
        return [list(order) for order, _, _ in self._raw.routes]

    @property
    def route_points(self) -> List[List[Tuple[float, ...]]]:
        """The points of each route, as ``points`` for ``order``."""
        if self._raw is None or not self._raw.routes:
            return [list(self.points)]
        dim = len(self.points[0]) if self.points else self.problem.dimension
        return [[tuple(p[:dim]) for p in pts] for _, pts, _ in self._raw.routes]

    @property
    def route_lengths(self) -> List[float]:
        """The length of each route."""
        if self._raw is None or not self._raw.routes:
            return [self.length]
        return [length for _, _, length in self._raw.routes]

    @property
    def route_begins(self) -> List[List[float]]:
        """With time windows or a horizon: for each route, when each entry of its order begins
        (service at a stop, as early as possible; 0 at the depot or start, the arrival at the
        end). Empty lists without timing."""
        if self._raw is None or not self._raw.begins:
            return [[] for _ in self.routes]
        return [list(b) for b in self._raw.begins]

    @property
    def infeasibility(self) -> str:
        """For status "infeasible": what the plan breaks (a route limit, a window or the horizon
        no plan met)."""
        return self._raw.infeasibility if self._raw is not None else ""

    def points_array(self):
        """The points as an n x dimension NumPy array."""
        import numpy as np
        return np.array(self.points, dtype=float)

    def to_json(self) -> str:
        """The solution JSON the command line writes: the benchmark formats' ``tour`` form for a
        closed tour of a benchmark file, else the routes form of the problem JSON."""
        p = self.problem
        if p._problem is not None:
            return _tspcn.routes_json(p._problem, self._raw)
        return _tspcn.solution_json(p._instance, self._raw, p.source, p._radius, p._no_depot)

    def save(self, path: Union[str, os.PathLike]) -> None:
        """Writes :meth:`to_json` to ``path``."""
        with open(os.fspath(path), "w") as f:
            f.write(self.to_json())

    def svg(self, path: Optional[Union[str, os.PathLike]] = None, title: str = "") -> str:
        """The SVG picture the command line draws; written to ``path`` when given."""
        text = _tspcn.svg(self.problem._instance, self._raw, title or f"length {self.length:.6f}")
        if path is not None:
            with open(os.fspath(path), "w") as f:
                f.write(text)
        return text


def _result(problem: Problem, raw: Any) -> Result:
    dim = problem.dimension if problem._instance.dimension == 3 else 2
    points = [tuple(p[:dim]) for p in raw.points]
    return Result(problem=problem, order=list(raw.order), points=points, length=raw.length,
                  open=raw.open, lower_bound=raw.lower_bound, status=raw.status,
                  stop_reason=raw.stop_reason, method=raw.method, seed=raw.seed,
                  statistics=raw.statistics, phases=raw.phases, _raw=raw)


def load(path: Union[str, os.PathLike], problem: Problem) -> Result:
    """Reads a solution JSON written for ``problem`` (by :meth:`Result.save` or the command line)."""
    path = os.fspath(path)
    if problem._problem is None:
        return _result(problem, _tspcn.read_solution(path, problem._instance))
    order = _tspcn.read_routes_order(path, problem._problem)
    with open(path) as f:
        doc = json.load(f)
    first = problem._instance.first_stop
    stops = {int(s["id"]) + first: [s["x"], s["y"], s.get("z", 0.0)]
             for s in doc["routes"][0]["stops"]}
    targets = problem.targets
    points = [stops[i] if i in stops else list(targets[i].anchor) for i in order]
    raw = _tspcn.make_result(problem._instance, order, points, not problem.closed)
    return _result(problem, raw)


ProgressCallback = Callable[[Dict[str, Any]], Optional[bool]]


def solve(problem: Problem, *, method: str = "heuristic", time_limit: float = 10.0,
          max_iterations: Optional[int] = None, seed: int = 1, threads: int = 1, starts: int = 1,
          population: int = 0, target_length: float = 0.0, gap: float = 1e-6,
          memory_limit_mb: float = 4096.0,
          incumbent_time: float = 0.0, arcs: int = 4, formulation: str = "cuts",
          free_points: bool = True, heuristic_start: bool = True, t0_algorithm: str = "B-OA",
          initial_routes: Union[None, str, os.PathLike, Result, Sequence[int]] = None,
          on_progress: Optional[ProgressCallback] = None, progress_interval: float = 2.0,
          stop: Optional[StopFlag] = None) -> Result:
    """Solves ``problem``; the keywords are the command line's options.

    ``method``: "heuristic" (default), "exact" (branch and bound: a proven optimum or a certified
    lower bound), "two-phase", "cutting-plane" or "t0" (the paper's methods, disks only).
    ``time_limit`` in seconds (0: none); ``max_iterations`` a deterministic budget (the same seed
    and budget give the same routes). ``population``: the heuristic's searches taking turns with
    a crossover (0: automatic, 3 on one route with one thread; 1: one search). ``threads``: the
    heuristic's islands or the exact method's parallel batches of nodes (with several vehicles:
    those of the single route's search and bound, and islands of the search on plans; not the
    paper's methods). An option of another method raises ValueError. ``gap`` and ``incumbent_time`` are the exact method's,
    ``memory_limit_mb`` its open nodes' limit and the address-space limit of each CBC, CLP or
    Bonmin process of the paper's methods and T0; ``arcs``, ``formulation``, ``free_points``, ``heuristic_start`` and
    ``t0_algorithm`` the paper's methods'. ``initial_routes``: a solution file, a Result or an
    order of instance ids to start from.
    ``on_progress(progress)`` is called every ``progress_interval`` seconds with a dict
    (seconds, best_length, iterations, lower_bound, open_nodes); returning True stops the solve.
    ``stop``: a :class:`StopFlag` another thread may set. Stopped either way, or by Ctrl-C, the
    best routes found are returned (stop_reason "interrupted").
    """
    if not isinstance(problem, Problem):
        raise TypeError("solve: expected a tspcn.Problem (from tspcn.read, tspcn.disks or "
                        "tspcn.from_targets)")
    if max_iterations is not None and max_iterations < 0:
        raise ValueError("max_iterations must be >= 0")
    if time_limit < 0 or not math.isfinite(time_limit):
        raise ValueError("time_limit must be a finite number >= 0")
    if progress_interval <= 0:
        raise ValueError("progress_interval must be > 0")
    order: List[int] = []
    if isinstance(initial_routes, Result):
        order = list(initial_routes.order)
    elif isinstance(initial_routes, (str, os.PathLike)):
        order = list(load(initial_routes, problem).order)
    elif initial_routes is not None:
        order = [int(i) for i in initial_routes]
    raw = _tspcn.solve(problem._instance, method, float(time_limit),
                       -1 if max_iterations is None else int(max_iterations), int(seed),
                       int(threads), int(starts), int(population), float(target_length), float(gap),
                       float(memory_limit_mb), float(incumbent_time), int(arcs), formulation,
                       bool(free_points), bool(heuristic_start), t0_algorithm, order, on_progress,
                       float(progress_interval), stop, problem._problem)
    return _result(problem, raw)


def plot(result: Union[Result, Problem], ax: Any = None, *, show_targets: bool = True):
    """Draws the targets (seen from above) and the route with matplotlib; returns the axes.

    Needs matplotlib (Debian: python3-matplotlib); raises ImportError without it.
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    problem = result.problem if isinstance(result, Result) else result
    if ax is None:
        _, ax = plt.subplots()
    if show_targets:
        for t in problem.targets:
            outline = t.outline(64)
            if len(outline) == 1:
                x, y = outline[0]
                marker = "s" if not t.is_stop else "."
                ax.plot([x], [y], marker, color="black" if not t.is_stop else "tab:gray")
            else:
                ax.add_patch(Polygon(outline, closed=True, facecolor="tab:blue", alpha=0.15,
                                     edgecolor="tab:blue", linewidth=0.5))
    if isinstance(result, Result):
        colours = ["tab:red", "tab:green", "tab:purple", "tab:orange", "tab:cyan", "tab:brown"]
        for r, points in enumerate(result.route_points):
            if not points:
                continue
            xs = [p[0] for p in points]
            ys = [p[1] for p in points]
            if not result.open:
                xs.append(xs[0])
                ys.append(ys[0])
            colour = colours[r % len(colours)]
            ax.plot(xs, ys, "-", color=colour, linewidth=1.0)
            ax.plot(xs, ys, ".", color=colour, markersize=3)
        what = "longest route" if result.problem.objective == "max" else "length"
        ax.set_title(f"{what} {result.objective:.6f} ({result.method}, {result.status})")
    ax.set_aspect("equal")
    ax.autoscale_view()
    return ax
