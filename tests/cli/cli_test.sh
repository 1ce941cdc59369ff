#!/usr/bin/env bash
# End-to-end checks of the tspcn command line: real benchmark solves verified by the independent
# checker, reproducibility under a deterministic budget, and clean failures on bad input.
# usage: cli_test.sh TSPCN_BINARY SHARED_DIR TEST_DATA_DIR
set -u
bin=$1 shared=$2 data=$3
verify="$shared/tools/verify-solution"
bench="$shared/benchmarks"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0
ok() { passed=$((passed + 1)); echo "ok: $1"; }
bad() { failed=$((failed + 1)); echo "FAILED: $1"; }

solve_and_verify() {  # name instance flags...
  local name=$1 inst=$2; shift 2
  if "$bin" solve "$inst" --max-iterations 300 --time-limit 60 --quiet --output "$tmp/$name.json" \
       --svg "$tmp/$name.svg" "$@" >"$tmp/$name.log" 2>&1 &&
     out=$("$verify" "$inst" "$tmp/$name.json" "$@") && [ -s "$tmp/$name.svg" ]; then
    ok "$name verified: $out"
  else
    bad "$name: $(tail -2 "$tmp/$name.log") $out"
  fi
}

solve_and_verify team1_100 "$bench/mennell/team1_100.cetsp"
solve_and_verify kroD100_or10 "$bench/mennell/kroD100.cetsp" --radius 3.899
solve_and_verify bubbles2_3d "$bench/mennell/bubbles2.cetsp" --3d
solve_and_verify tp-30-1 "$bench/behdani/tp-30-1" --radius 0.25
solve_and_verify car_door_25 "$bench/car_door/car_door_25.cetsp" --no-depot
solve_and_verify d493_or30 "$bench/mennell/d493.cetsp" --radius 11.2356

# The paper's methods (CBC) on the welding case: a time-limited two-phase run still writes a
# verified tour; cutting-plane reports its cut rounds.
paper_method() {  # name method flags...
  local name=$1 method=$2; shift 2
  local inst="$bench/car_door/car_door_25.cetsp"
  if "$bin" solve "$inst" --method "$method" --quiet --output "$tmp/$name.json" "$@" >"$tmp/$name.log" 2>&1 &&
     out=$("$verify" "$inst" "$tmp/$name.json") && grep -q "^phase" "$tmp/$name.log"; then
    ok "$name verified: $out ($(grep -c '^phase' "$tmp/$name.log") phases)"
  else
    bad "$name: $(tail -3 "$tmp/$name.log") $out"
  fi
}
paper_method two_phase_car_door two-phase --time-limit 4
paper_method cutting_plane_car_door cutting-plane --time-limit 60
if grep -q "CBC solves [1-9]" "$tmp/cutting_plane_car_door.log"; then ok "cut rounds reported"; else bad "no cut rounds"; fi
if "$bin" export-model "$bench/car_door/car_door_25.cetsp" --model t0 --output "$tmp/t0.lp" >/dev/null &&
   grep -q "^ cone_0_1: \[" "$tmp/t0.lp" && grep -q "^End" "$tmp/t0.lp"; then ok "export-model t0"; else bad "export-model t0"; fi

# The exact method proves a published optimum (rotatingDiamonds1: 32.389) and writes its bound.
inst="$bench/mennell/rotatingDiamonds1.cetsp"
if "$bin" solve "$inst" --method exact --time-limit 120 --incumbent-time 0.05 --quiet --output "$tmp/exact.json" >"$tmp/exact.log" 2>&1 &&
   out=$("$verify" "$inst" "$tmp/exact.json") &&
   python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); assert s["status"]=="optimal" and abs(s["length"]-32.389)<1e-3 and s["lower_bound"]<=s["length"], s' "$tmp/exact.json"; then
  ok "exact proves rotatingDiamonds1 optimal: $out"
else
  bad "exact rotatingDiamonds1: $(tail -3 "$tmp/exact.log") $out"
fi

# Fleets without a common point: cycles without a depot and paths free at both ends, checked by
# the independent routes checker against the problem convert writes.
for ends in "--no-depot" "--no-depot --open"; do
  if "$bin" convert "$bench/mennell/team1_100.cetsp" $ends --vehicles 3 --objective max --output "$tmp/free.problem.json" >/dev/null &&
     "$bin" solve "$tmp/free.problem.json" --max-iterations 50 --quiet --output "$tmp/free.json" >/dev/null 2>&1 &&
     "$shared/tools/verify-routes" "$tmp/free.problem.json" "$tmp/free.json" >/dev/null; then
    ok "three vehicles with $ends: verified"
  else
    bad "three vehicles with $ends"
  fi
done

# --initial-tour: a run from a written solution is no longer than it; a foreign file is refused.
inst="$bench/mennell/team2_200.cetsp"
if "$bin" solve "$inst" --max-iterations 100 --quiet --output "$tmp/first.json" >/dev/null 2>&1 &&
   "$bin" solve "$inst" --max-iterations 0 --initial-tour "$tmp/first.json" --quiet --output "$tmp/again.json" >/dev/null 2>&1 &&
   "$verify" "$inst" "$tmp/again.json" >/dev/null &&
   python3 -c 'import json,sys; a,b=(json.load(open(f))["length"] for f in sys.argv[1:]); sys.exit(0 if b <= a*(1+1e-9) else 1)' "$tmp/first.json" "$tmp/again.json"; then
  ok "--initial-tour starts from a solution"
else
  bad "--initial-tour"
fi

# Reproducible: same seed and iteration budget, same tour.
for k in 1 2; do
  "$bin" solve "$bench/mennell/team2_200.cetsp" --max-iterations 500 --time-limit 0 --seed 5 --quiet \
    --output "$tmp/repeat$k.json" >/dev/null 2>&1
done
if python3 -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if a["tour"]==b["tour"] and a["length"]==b["length"] else 1)' \
     "$tmp/repeat1.json" "$tmp/repeat2.json"; then ok "same seed and budget give the same tour"; else bad "runs differ"; fi

# --threads: islands; same seed, threads and budget, same tour, verified.
for k in 1 2; do
  "$bin" solve "$bench/mennell/team2_200.cetsp" --max-iterations 300 --time-limit 0 --seed 5 --threads 2 \
    --quiet --output "$tmp/threads$k.json" >/dev/null 2>&1
done
if "$verify" "$bench/mennell/team2_200.cetsp" "$tmp/threads1.json" >/dev/null &&
   python3 -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if a["tour"]==b["tour"] and a["length"]==b["length"] else 1)' \
     "$tmp/threads1.json" "$tmp/threads2.json"; then ok "--threads 2: verified, same tour twice"; else bad "--threads 2"; fi

# --starts: several first tours, all built under an iteration budget; verified, counted in the JSON.
if "$bin" solve "$bench/mennell/team2_200.cetsp" --max-iterations 20 --time-limit 0 --starts 3 --population 1 \
     --quiet --output "$tmp/starts.json" >/dev/null 2>&1 &&
   "$verify" "$bench/mennell/team2_200.cetsp" "$tmp/starts.json" >/dev/null &&
   python3 -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))["statistics"]["starts"]==3 else 1)' \
     "$tmp/starts.json"; then ok "--starts 3: verified, 3 first tours"; else bad "--starts 3"; fi

# The population (the default with one thread): verified, every search's iterations within the
# budget, the same tour twice (1200 iterations: the first search stalls and the others start).
for k in 1 2; do
  "$bin" solve "$bench/mennell/team2_200.cetsp" --max-iterations 1200 --time-limit 0 --population 3 \
    --quiet --output "$tmp/population$k.json" >/dev/null 2>&1
done
if "$verify" "$bench/mennell/team2_200.cetsp" "$tmp/population1.json" >/dev/null &&
   python3 -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if a["tour"]==b["tour"] and a["statistics"]["iterations"]==1200 and a["statistics"]["starts"]==3 else 1)' \
     "$tmp/population1.json" "$tmp/population2.json"; then ok "--population 3: verified, 1200 iterations in all, 3 first tours, same tour twice"; else bad "--population 3"; fi

# The native format (not read by the checker): the tour must cover every disk.
if "$bin" solve "$data/good/native.csv" --max-iterations 50 --quiet --output "$tmp/native.json" >/dev/null &&
   python3 - "$tmp/native.json" <<'PY'
import json, math, sys
s = json.load(open(sys.argv[1]))
disks = {0: (0, 0, 0), 1: (10, 0, 1), 2: (-10, 0, 2)}  # depot first, then file order
assert sorted(p["id"] for p in s["tour"]) == [0, 1, 2]
for p in s["tour"]:
    x, y, r = disks[p["id"]]
    assert math.hypot(p["x"] - x, p["y"] - y) <= r + 1e-9, p
assert abs(s["length"] - 2 * (9 + 8)) < 1e-6, s["length"]
PY
then ok "native CSV solved to the known optimum 34"; else bad "native CSV"; fi
# Problem JSON: cone caps cut by the envelope, verified by verify-routes; a flat cone problem
# equals the disk instance with r = R sin(alpha) (the cap's shadow; the plane z = R cos(alpha) is
# in the envelope), both proven by the exact method.
problems="$bench/problems"
solve_problem() {  # name problem flags...
  local name=$1 prob=$2; shift 2
  if "$bin" solve "$prob" --quiet --output "$tmp/$name.json" --svg "$tmp/$name.svg" "$@" >"$tmp/$name.log" 2>&1 &&
     out=$("$shared/tools/verify-routes" "$prob" "$tmp/$name.json") && [ -s "$tmp/$name.svg" ]; then
    ok "$name verified: $out"
  else
    bad "$name: $(tail -2 "$tmp/$name.log") $out"
  fi
}
solve_problem cones_skin "$problems/cones/car_door_25_skin.json" --max-iterations 5 --time-limit 60
solve_problem cones_flat_exact "$problems/cones/car_door_flat_a45_R200.json" --method exact --time-limit 120
"$bin" solve "$bench/car_door/car_door_25.cetsp" --no-depot --radius 141.4213562373095 --method exact --time-limit 120 --quiet >"$tmp/disks_equal.log" 2>&1
cone=$(awk '/^length/ {print $2}' "$tmp/cones_flat_exact.log")
disk=$(awk '/^length/ {print $2}' "$tmp/disks_equal.log")
if grep -q "status optimal" "$tmp/cones_flat_exact.log" && grep -q "status optimal" "$tmp/disks_equal.log" &&
   awk -v a="$cone" -v b="$disk" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-6 * b) }'; then
  ok "flat cones (a45, R200) = disks of radius 200 sin 45: $cone vs $disk"
else
  bad "flat cones vs disks: $cone vs $disk"
fi
# convert: a benchmark instance as a problem JSON is the same problem (same tour length under the
# same deterministic budget), and verify-routes accepts its routes.
if "$bin" convert "$bench/mennell/team1_100.cetsp" --output "$tmp/t1.problem.json" >/dev/null &&
   "$bin" solve "$tmp/t1.problem.json" --max-iterations 100 --time-limit 0 --quiet --output "$tmp/t1.routes.json" >"$tmp/t11.log" &&
   "$bin" solve "$bench/mennell/team1_100.cetsp" --max-iterations 100 --time-limit 0 --quiet >"$tmp/t12.log" &&
   "$shared/tools/verify-routes" "$tmp/t1.problem.json" "$tmp/t1.routes.json" >/dev/null &&
   [ "$(grep '^length' "$tmp/t11.log")" = "$(grep '^length' "$tmp/t12.log")" ]; then
  ok "convert: the same problem ($(grep '^length' "$tmp/t11.log"))"
else
  bad "convert: $(grep '^length' "$tmp/t11.log") vs $(grep '^length' "$tmp/t12.log")"
fi
# Open routes: two path benchmarks proven by the exact method; --open/--start/--end on a benchmark
# instance give the problem that convert writes with the same flags (the shared path problem for
# --open), solved to the same length, and verify-routes accepts the routes.
solve_problem path_free_end_exact "$problems/paths/team1_100_free_end.json" --method exact --time-limit 120
solve_problem path_to_corner_exact "$problems/paths/kroD100_or10_to_corner.json" --method exact --time-limit 120
for name in path_free_end_exact path_to_corner_exact; do
  if grep -q "status optimal" "$tmp/$name.log"; then ok "$name: proven optimal"; else bad "$name: not proven"; fi
done
open_route() {  # name instance flags...
  local name=$1 inst=$2; shift 2
  if "$bin" convert "$inst" "$@" --output "$tmp/$name.problem.json" >/dev/null &&
     "$bin" solve "$inst" "$@" --max-iterations 50 --time-limit 0 --quiet --output "$tmp/$name.routes.json" --svg "$tmp/$name.svg" >"$tmp/$name.1.log" &&
     "$bin" solve "$tmp/$name.problem.json" --max-iterations 50 --time-limit 0 --quiet >"$tmp/$name.2.log" &&
     out=$("$shared/tools/verify-routes" "$tmp/$name.problem.json" "$tmp/$name.routes.json") &&
     grep -q polyline "$tmp/$name.svg" &&
     [ "$(grep '^length' "$tmp/$name.1.log")" = "$(grep '^length' "$tmp/$name.2.log")" ]; then
    ok "$name: $out"
  else
    bad "$name: $(grep '^length' "$tmp/$name.1.log") vs $(grep '^length' "$tmp/$name.2.log") $out"
  fi
}
open_route open_from_depot "$bench/mennell/team1_100.cetsp" --open
open_route open_free_ends "$bench/mennell/team1_100.cetsp" --no-depot --open
open_route open_start_end "$bench/mennell/kroD100.cetsp" --radius 3.899 --no-depot --start 0,0 --end 39.46,19.82
open_route open_free_start_3d "$bench/mennell/bubbles2.cetsp" --3d --no-depot --end 0,0,5
if python3 - "$tmp/open_from_depot.problem.json" "$problems/paths/team1_100_free_end.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert a == b, "convert --open differs from the shared path problem"
PY
then ok "convert --open = paths/team1_100_free_end.json"; else bad "convert --open differs"; fi

# Fleets: a shared fleet problem, and --vehicles/--objective/--max-route-length on a benchmark
# instance (the problem convert writes with the same flags), checked by verify-routes; a route
# limit no target fits in alone: exit 3, a file that says "infeasible", which the checker refuses.
solve_problem fleet_k3_max "$problems/fleet/kroD100_or10_k3_max.json" --max-iterations 30 --time-limit 60
solve_problem fleet_k4_sum_limit "$problems/fleet/team1_100_k4_sum_L240.331.json" --max-iterations 30 --time-limit 60
if "$bin" convert "$bench/mennell/team1_100.cetsp" --vehicles 3 --objective max --output "$tmp/f3.problem.json" >/dev/null &&
   "$bin" solve "$bench/mennell/team1_100.cetsp" --vehicles 3 --objective max --max-iterations 20 --time-limit 0 --quiet \
     --output "$tmp/f3.routes.json" --svg "$tmp/f3.svg" >"$tmp/f3.log" &&
   out=$("$shared/tools/verify-routes" "$tmp/f3.problem.json" "$tmp/f3.routes.json") &&
   grep -q "routes 3:" "$tmp/f3.log" && grep -q "route 3:" "$tmp/f3.svg"; then
  ok "--vehicles 3 --objective max on team1_100: $out"
else
  bad "--vehicles 3 on team1_100: $(tail -3 "$tmp/f3.log") $out"
fi
"$bin" solve "$bench/mennell/team1_100.cetsp" --vehicles 2 --max-route-length 1 --max-iterations 5 --time-limit 0 --quiet \
  --output "$tmp/inf.json" >"$tmp/inf.log" 2>"$tmp/inf.err"
rc=$?
"$bin" convert "$bench/mennell/team1_100.cetsp" --vehicles 2 --max-route-length 1 --output "$tmp/inf.problem.json" >/dev/null
if [ $rc -eq 3 ] && grep -q '"status": "infeasible"' "$tmp/inf.json" && grep -q "even alone" "$tmp/inf.err" &&
   ! "$shared/tools/verify-routes" "$tmp/inf.problem.json" "$tmp/inf.json" >/dev/null 2>&1; then
  ok "an impossible route limit: exit 3, $(head -1 "$tmp/inf.err")"
else
  bad "impossible route limit: exit $rc, $(head -2 "$tmp/inf.err")"
fi

# Time windows: UAV problems (one vehicle, two) solved on time and checked, the stops carrying
# their service's begin; a window no vehicle can reach in time: exit 3, "infeasible", the target
# named; windows the reader refuses.
solve_problem uav_20_k1 "$problems/windows/uav_20_k1.json" --max-iterations 30 --time-limit 60
solve_problem uav_100_k2 "$problems/windows/uav_100_k2.json" --max-iterations 10 --time-limit 60
if grep -q '"begin"' "$tmp/uav_100_k2.json"; then ok "stops carry begin"; else bad "no begin in the stops"; fi
cat >"$tmp/uav_late.json" <<'JSON'
{"dimension": 2, "depot": [0, 0], "speed": 10,
 "targets": [{"type": "disk", "center": [500, 0], "radius": 20, "window": [0, 30], "service": 5},
             {"type": "disk", "center": [0, 100], "radius": 20, "window": [0, 300]}]}
JSON
"$bin" solve "$tmp/uav_late.json" --max-iterations 5 --time-limit 0 --quiet --output "$tmp/uav_late.sol.json" \
  >"$tmp/uav_late.log" 2>"$tmp/uav_late.err"
rc=$?
if [ $rc -eq 3 ] && grep -q '"status": "infeasible"' "$tmp/uav_late.sol.json" &&
   grep -q "target 0 cannot be reached in time even alone" "$tmp/uav_late.err" &&
   ! "$shared/tools/verify-routes" "$tmp/uav_late.json" "$tmp/uav_late.sol.json" >/dev/null 2>&1; then
  ok "a window no vehicle reaches in time: exit 3, $(head -1 "$tmp/uav_late.err")"
else
  bad "unreachable window: exit $rc, $(head -2 "$tmp/uav_late.err")"
fi
printf '{"dimension": 2, "depot": [0, 0],\n "targets": [\n' >"$tmp/uav_bad.json"
printf '  {"type": "disk", "center": [5, 0], "radius": 1},\n' >>"$tmp/uav_bad.json"
printf '  {"type": "disk", "center": [5, 5], "radius": 1, "window": [9, 3]}]}\n' >>"$tmp/uav_bad.json"
printf '{"dimension": 2, "targets": [{"type": "disk", "center": [5, 0], "radius": 1, "window": [0, 9]},\n' >"$tmp/uav_cycle.json"
printf '  {"type": "disk", "center": [0, 5], "radius": 1}]}\n' >>"$tmp/uav_cycle.json"

expect_failure() {  # description expected-text command...
  local what=$1 text=$2; shift 2
  "$@" >"$tmp/err.out" 2>"$tmp/err.txt"
  local rc=$?
  if [ $rc -ne 0 ] && [ $rc -lt 128 ] && grep -q -- "$text" "$tmp/err.txt"; then
    ok "$what (exit $rc: $(head -1 "$tmp/err.txt"))"
  else
    bad "$what: exit $rc, stderr: $(head -2 "$tmp/err.txt")"
  fi
}
expect_failure "missing file" "no_such.cetsp" "$bin" solve "$tmp/no_such.cetsp"
expect_failure "NaN radius names file and line" "nan_radius.cetsp:2:" "$bin" solve "$data/broken/nan_radius.cetsp"
expect_failure "empty file" "no data lines" "$bin" solve "$data/broken/empty.cetsp"
expect_failure "negative --radius" "radius" "$bin" solve "$bench/mennell/team1_100.cetsp" --radius -2
expect_failure "unknown flag" "--frobnicate" "$bin" solve "$bench/mennell/team1_100.cetsp" --frobnicate
expect_failure "unknown method" "method" "$bin" solve "$bench/mennell/team1_100.cetsp" --method magic
expect_failure "Behdani without radius" "--radius" "$bin" solve "$bench/behdani/tp-30-1"
expect_failure "unwritable output" "cannot write" "$bin" solve "$data/good/native.csv" --max-iterations 1 --quiet --output /nonexistent/dir/s.json
expect_failure "too few arcs" "--arcs" "$bin" solve "$data/good/native.csv" --method two-phase --arcs 2
expect_failure "negative incumbent time" "--incumbent-time" "$bin" solve "$data/good/native.csv" --method exact --incumbent-time -1
expect_failure "zero threads" "--threads" "$bin" solve "$data/good/native.csv" --threads 0
expect_failure "zero starts" "--starts" "$bin" solve "$data/good/native.csv" --starts 0
expect_failure "a population with threads" "one thread" "$bin" solve "$bench/mennell/team1_100.cetsp" --population 3 --threads 2
expect_failure "a population with the exact method" "one thread" "$bin" solve "$bench/mennell/team1_100.cetsp" --population 2 --method exact
expect_failure "the two-phase method's --formulation with the heuristic" "two-phase method's" "$bin" solve "$data/good/native.csv" --formulation linked
expect_failure "--gap with the heuristic" "exact method's" "$bin" solve "$data/good/native.csv" --gap 0.01
expect_failure "--t0-algorithm with the exact method" "method t0's" "$bin" solve "$data/good/native.csv" --method exact --t0-algorithm B-BB
expect_failure "--threads with the two-phase method" "--threads" "$bin" solve "$data/good/native.csv" --method two-phase --threads 2
expect_failure "--starts with an initial tour" "--starts" "$bin" solve "$bench/mennell/team2_200.cetsp" --starts 3 --initial-tour "$tmp/first.json"
expect_failure "--max-iterations with the two-phase method" "--max-iterations" "$bin" solve "$data/good/native.csv" --method two-phase --max-iterations 10
expect_failure "--target-length with the cutting-plane method" "--target-length" "$bin" solve "$data/good/native.csv" --method cutting-plane --target-length 10
expect_failure "a population with a fleet" "one route" "$bin" solve "$bench/mennell/team1_100.cetsp" --population 2 --vehicles 2
expect_failure "two-phase in 3D" "2D" "$bin" solve "$bench/mennell/bubbles2.cetsp" --3d --method two-phase
expect_failure "a fleet with the exact method" "heuristic only" "$bin" solve "$bench/mennell/team1_100.cetsp" --vehicles 2 --method exact
expect_failure "--vehicles with a problem file" "benchmark formats" "$bin" solve "$problems/fleet/team1_100_k2_max.json" --vehicles 3
expect_failure "--vehicles 0" "--vehicles" "$bin" solve "$bench/mennell/team1_100.cetsp" --vehicles 0
expect_failure "a fleet in export-model" "single-route" "$bin" export-model "$bench/mennell/team1_100.cetsp" --model t1 --vehicles 2 --output "$tmp/x.lp"
expect_failure "unknown model" "--model" "$bin" export-model "$data/good/native.csv" --model t5 --output "$tmp/x.lp"
expect_failure "initial tour of another instance" "tour" "$bin" solve "$bench/mennell/team1_100.cetsp" --initial-tour "$tmp/first.json"
expect_failure "problem JSON with --radius" "benchmark formats" "$bin" solve "$problems/cones/car_door_25_skin.json" --radius 3
expect_failure "a window closing before it opens" "uav_bad.json:4: target 1" "$bin" solve "$tmp/uav_bad.json"
expect_failure "a window on a cycle without a depot" "need a depot or a start" "$bin" solve "$tmp/uav_cycle.json"
expect_failure "paper's method on cones" "circles only" "$bin" solve "$problems/cones/car_door_25_skin.json" --method two-phase
expect_failure "--start with a depot" "--no-depot" "$bin" solve "$bench/mennell/team1_100.cetsp" --start 1,2
expect_failure "problem JSON with --open" "benchmark formats" "$bin" solve "$problems/paths/team1_100_free_end.json" --open
expect_failure "paper's method on a path" "closed tours only" "$bin" solve "$bench/mennell/team1_100.cetsp" --open --method two-phase
expect_failure "--end with z in 2D" "--3d" "$bin" solve "$bench/mennell/team1_100.cetsp" --end 1,2,3
expect_failure "--end not a point" "X,Y" "$bin" solve "$bench/mennell/team1_100.cetsp" --end 1,x
expect_failure "export of a path" "open route" "$bin" export-model "$bench/mennell/team1_100.cetsp" --open --model t0 --output "$tmp/x.lp"
expect_failure "t0 on a path" "closed tours only" "$bin" solve "$bench/mennell/team1_100.cetsp" --open --method t0
expect_failure "t0 on cones" "circles only" "$bin" solve "$problems/cones/car_door_25_skin.json" --method t0
expect_failure "t0 above its size guard" "at most 100 targets" "$bin" solve "$bench/mennell/bubbles6.cetsp" --method t0
if "$bin" --version | grep -q tspcn && "$bin" solve --help | grep -q -- --time-limit; then ok "--version and --help"; else bad "--version/--help"; fi

# Hostile input (docs/formats.md, "Hostile input"): each file is solved by the heuristic and the
# exact method, and the tour is verified and free of NaN; or the run fails cleanly naming the file.
python3 - "$tmp" <<'PY'
import math, sys
d = sys.argv[1]
def write(name, lines):
    with open(f"{d}/{name}", "w", encoding="utf-8", newline="") as f:
        f.write("".join(lines))
ring = [f"{3 * math.cos(k)} {3 * math.sin(k)} 0 0.5\n" for k in range(12)]
write("bom.cetsp", ["\ufeff//Depot: 0, 0, 0\n"] + ring)
write("bom_plain.cetsp", ["//Depot: 0, 0, 0\n"] + ring)  # the checker reads no byte-order mark
write("huge_coordinates.cetsp", ["//Depot: 1e15, 1e15, 0\n"] + [f"{1e15 + 40 * math.cos(k)} {1e15 + 40 * math.sin(k)} 0 2\n" for k in range(15)])
write("tiny_coordinates.cetsp", [f"{1e-10 * math.cos(k)} {1e-10 * math.sin(k)} 0 1e-12\n" for k in range(15)])
write("identical.cetsp", ["//Depot: 0, 0, 0\n"] + ["5 5 0 1\n"] * 30)
write("nested.cetsp", ["//Depot: 0, 0, 0\n"] + [f"7 7 0 {r}\n" for r in range(1, 31)])
write("two_depots.cetsp", ["//Depot: 0, 0, 0\n", "1 2 0 0.5\n", "//Depot is 3, 3, 0\n", "4 5 0 0.5\n"])
PY
hostile() {  # name instance instance-for-the-checker flags...
  local name=$1 inst=$2 checked=$3; shift 3
  for method in heuristic exact; do
    if "$bin" solve "$inst" --method "$method" --max-iterations 100 --time-limit 20 --quiet \
         --output "$tmp/$name.$method.json" "$@" >"$tmp/$name.log" 2>&1 &&
       out=$("$verify" "$checked" "$tmp/$name.$method.json" "$@") &&
       python3 -c 'import json, math, sys
s = json.load(open(sys.argv[1]), parse_constant=lambda c: sys.exit("JSON constant " + c))
finite = lambda v: isinstance(v, (int, float)) and math.isfinite(v)
assert finite(s["length"]) and all(finite(t[k]) for t in s["tour"] for k in ("x", "y")), "not finite"' \
         "$tmp/$name.$method.json"; then
      ok "hostile $name, $method: $out"
    else
      bad "hostile $name, $method: $(tail -2 "$tmp/$name.log") $out"
    fi
  done
}
hostile bom "$tmp/bom.cetsp" "$tmp/bom_plain.cetsp"
for f in huge_coordinates tiny_coordinates identical nested; do hostile $f "$tmp/$f.cetsp" "$tmp/$f.cetsp"; done
hostile huge_radius "$bench/mennell/kroD100.cetsp" "$bench/mennell/kroD100.cetsp" --radius 1e9
expect_failure "two depot comments name both lines" "two_depots.cetsp:3: a second depot comment (the first is on line 1)" "$bin" solve "$tmp/two_depots.cetsp"

# Stops inside the external solvers (CBC, CLP run in child processes): the limits are generous
# here (sanitizer builds are slow); bench/stop_times measures them.
stops_within() {  # description seconds signal-after|limit instance flags...
  local what=$1 most=$2 after=$3 inst=$4; shift 4
  local start end pid rc
  start=$(date +%s.%N)
  "$bin" solve "$inst" --quiet --output "$tmp/stop.json" "$@" >"$tmp/stop.log" 2>&1 &
  pid=$!
  if [ "$after" != limit ]; then sleep "$after"; kill -INT $pid; fi
  wait $pid; rc=$?
  end=$(date +%s.%N)
  local took
  took=$(python3 -c "print(f'{$end - $start:.2f}')")
  if [ $rc -eq 0 ] && python3 -c "import sys; sys.exit(0 if $end - $start <= $most else 1)" &&
     out=$("$verify" "$inst" "$tmp/stop.json"); then
    ok "$what ($took s: $out)"
  else
    bad "$what (exit $rc after $took s: $(tail -2 "$tmp/stop.log"))"
  fi
}
# 10^6 disks (centres uniform in a square of side 10^4, radii 0.5-2, as bench/scale): a checked
# tour within the time limit.
python3 -c 'import random
r = random.Random(1)
with open("'"$tmp"'/million.cetsp", "w") as f:
    f.writelines(f"{r.uniform(0, 1e4):.4f} {r.uniform(0, 1e4):.4f} 0 {r.uniform(0.5, 2):.4f}\n" for _ in range(10**6))'
if ldd "$bin" | grep -q libasan; then  # about 3 times slower there
  echo "skipped: 10^6 disks (AddressSanitizer build)"
else  # 20.9 s alone on the 2-core machine; beside the other tests (ctest -j2) it may take longer
  stops_within "10^6 disks at 20 s" 40 limit "$tmp/million.cetsp" --time-limit 20
fi
stops_within "SIGINT inside CBC" 6 2 "$bench/mennell/kroD100.cetsp" --method cutting-plane --time-limit 60
stops_within "two-phase 0.3 s on 185 disks" 4 limit "$bench/mennell/bubbles4.cetsp" --method two-phase --time-limit 0.3
if ldd "$bin" | grep -q libasan; then  # an AddressSanitizer build sets no address-space limit
  echo "skipped: CBC out of memory, the heuristic out of memory, peak memory (AddressSanitizer build)"
else
  expect_failure "CBC out of memory names the limit" "raise --memory-limit" "$bin" solve "$bench/mennell/kroD100.cetsp" --method cutting-plane --memory-limit 20 --time-limit 20
  expect_failure "the heuristic out of memory names the limit" "raise --memory-limit" "$bin" solve "$bench/large/usa13509.cetsp" --no-depot --memory-limit 5 --time-limit 20
  expect_failure "--memory-limit with a parallel heuristic" "one thread" "$bin" solve "$bench/mennell/kroD100.cetsp" --memory-limit 50 --threads 2
  # The exact method's open nodes within --memory-limit 10: there it goes depth first (and on to
  # the time limit); its peak resident memory (of the process, measured by the kernel) at most the
  # limit and the program's own 20 MiB.
  if out=$(python3 - "$bin" "$bench/mennell/bubbles4.cetsp" "$tmp/mem.json" <<'PY'
import re, resource, subprocess, sys
bin, inst, sol = sys.argv[1:]
p = subprocess.run([bin, "solve", inst, "--method", "exact", "--memory-limit", "10", "--time-limit", "8",
                    "--quiet", "--output", sol], capture_output=True, text=True)
peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0  # MiB
m = re.search(r"depth first (\d+)", p.stdout)
deep = int(m.group(1)) if m else 0
timed = "stop reason time limit" in p.stdout
print(f"peak {peak:.1f} MiB, {deep} nodes depth first" + ("" if timed else ", " + p.stdout[-200:]))
sys.exit(0 if p.returncode == 0 and timed and deep > 0 and peak <= 10 + 20 else 1)
PY
  ) && out2=$("$verify" "$bench/mennell/bubbles4.cetsp" "$tmp/mem.json"); then
    ok "exact --memory-limit 10 on bubbles4: $out, $out2"
  else
    bad "exact --memory-limit 10: $out"
  fi
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
