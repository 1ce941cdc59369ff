cmake_minimum_required(VERSION 3.25)
project(tspcn VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TSPCN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TSPCN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TSPCN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TSPCN_PYTHON "Build the Python package (pybind11-dev, python3-dev; docs/python.md)" ON)
option(TSPCN_FUZZ "Build the libFuzzer targets of fuzz/ (clang; docs/hardening.md)" OFF)
option(TSPCN_TSAN "Build with ThreadSanitizer (the parallel searches; docs/hardening.md)" OFF)

# The certificate's rounding-error bound assumes IEEE arithmetic: never -ffast-math.
add_compile_options(-Wall -Wextra -Wpedantic -fno-fast-math)
if(TSPCN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TSPCN_SANITIZE AND TSPCN_TSAN)
  message(FATAL_ERROR "TSPCN_SANITIZE and TSPCN_TSAN cannot be combined: build them apart")
endif()
if(TSPCN_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(TSPCN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
pkg_check_modules(BONMIN REQUIRED IMPORTED_TARGET bonmin)

add_library(tspcn
  src/instance.cpp
  src/route.cpp
  src/target.cpp
  src/shapes/shape.cpp
  src/shapes/registry.cpp
  src/shapes/ball.cpp
  src/shapes/point.cpp
  src/shapes/cone_cap.cpp
  src/shapes/polygon.cpp
  src/shapes/envelope_clip.cpp
  src/geometry/point_between.cpp
  src/geometry/dominance.cpp
  src/io/number_parser.cpp
  src/io/instance_reader.cpp
  src/io/solution_json.cpp
  src/io/svg_writer.cpp
  src/io/json_lines.cpp
  src/io/problem_reader.cpp
  src/io/routes_json.cpp
  src/fleet/route_ends.cpp
  src/fleet/plan.cpp
  src/fleet/schedule.cpp
  src/fleet/plan_legs.cpp
  src/fleet/route_optimizer.cpp
  src/fleet/split.cpp
  src/fleet/inter_route_descent.cpp
  src/fleet/regroup.cpp
  src/fleet/fleet_bounds.cpp
  src/fleet/forest_bound.cpp
  src/fleet/plan_search.cpp
  src/fleet/fleet_search.cpp
  src/tour/changed_arcs.cpp
  src/tour/boundary_newton.cpp
  src/tour/fixed_order_optimizer.cpp
  src/tour/order_certificate.cpp
  src/tour/closed_length.cpp
  src/tour/points_inside.cpp
  src/tour/route_legs.cpp
  src/heuristic/neighbor_lists.cpp
  src/heuristic/construction.cpp
  src/heuristic/route_opening.cpp
  src/heuristic/cheapest_insertion.cpp
  src/heuristic/skeleton_search.cpp
  src/heuristic/local_search.cpp
  src/heuristic/tour_state.cpp
  src/heuristic/two_opt.cpp
  src/heuristic/three_opt.cpp
  src/heuristic/or_opt.cpp
  src/heuristic/leg_insertion.cpp
  src/heuristic/segment_swap.cpp
  src/heuristic/ruin_and_recreate.cpp
  src/heuristic/shared_edge_crossover.cpp
  src/heuristic/acceptance.cpp
  src/heuristic/iterated_local_search.cpp
  src/heuristic/enumeration.cpp
  src/milp/lp_writer.cpp
  src/milp/cbc_solver.cpp
  src/milp/cbc_common.cpp
  src/milp/cbc_branch_and_cut.cpp
  src/milp/root_cut_loop.cpp
  src/milp/child_process.cpp
  src/milp/bonmin_solver.cpp
  src/seed_models/arc_points.cpp
  src/seed_models/arc_model.cpp
  src/seed_models/subtour_loop.cpp
  src/seed_models/max_flow.cpp
  src/seed_models/min_cut.cpp
  src/seed_models/lp_subtour_cuts.cpp
  src/seed_models/paper_models.cpp
  src/seed_models/phase_two.cpp
  src/seed_models/paper_methods.cpp
  src/seed_models/t1_branch_cut.cpp
  src/seed_models/t1_cuts.cpp
  src/seed_models/t1_order_search.cpp
  src/seed_models/t0_method.cpp
  src/seed_models/model_export.cpp
  src/exact/coverage.cpp
  src/exact/greedy_completion.cpp
  src/exact/insertion_bound.cpp
  src/exact/open_node.cpp
  src/exact/worker_team.cpp
  src/exact/branch_and_bound.cpp
  src/solve.cpp
)
target_include_directories(tspcn PUBLIC include PRIVATE src)
target_link_libraries(tspcn PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json fmt::fmt PkgConfig::CBC PkgConfig::BONMIN)
target_compile_definitions(tspcn PUBLIC TSPCN_VERSION="${PROJECT_VERSION}")
if(TSPCN_PYTHON)
  # Linked into the Python extension too. -fno-semantic-interposition keeps the code as the
  # executable's (calls inside the library are not routed through the PLT).
  set_target_properties(tspcn PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(tspcn PRIVATE -fno-semantic-interposition)
endif()

add_executable(tspcn_cli app/main.cpp)
set_target_properties(tspcn_cli PROPERTIES OUTPUT_NAME tspcn)
target_link_libraries(tspcn_cli PRIVATE tspcn CLI11::CLI11 fmt::fmt Threads::Threads)

if(TSPCN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TSPCN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TSPCN_FUZZ)
  add_subdirectory(fuzz)
endif()
if(TSPCN_PYTHON)
  # Debian's interpreter, whose site packages hold numpy, pytest and matplotlib (another python3
  # may come first on PATH); -DPYTHON_EXECUTABLE=... chooses another.
  if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(pybind11 2.10 CONFIG REQUIRED)
  add_subdirectory(python)
endif()
