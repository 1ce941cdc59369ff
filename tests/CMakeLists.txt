find_package(GTest REQUIRED)
find_program(TSPCN_CBC_EXECUTABLE cbc REQUIRED)
include(GoogleTest)

set(TSPCN_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared benchmark folder")

add_executable(tspcn_tests
  io/instance_reader_test.cpp
  io/solution_io_test.cpp
  io/problem_reader_test.cpp
  geometry/point_between_test.cpp
  geometry/dominance_test.cpp
  tour/fixed_order_optimizer_test.cpp
  tour/points_inside_test.cpp
  tour/changed_arcs_test.cpp
  tour/solve_local_test.cpp
  tour/boundary_newton_test.cpp
  tour/order_certificate_test.cpp
  tour/block_tridiagonal_test.cpp
  tour/log1p_ratio_test.cpp
  tour/route_legs_test.cpp
  tour/path_following_test.cpp
  heuristic/tour_state_test.cpp
  heuristic/three_opt_test.cpp
  heuristic/shared_edge_crossover_test.cpp
  heuristic/acceptance_test.cpp
  heuristic/cheapest_insertion_test.cpp
  heuristic/neighbor_lists_test.cpp
  heuristic/skeleton_search_test.cpp
  heuristic/solve_test.cpp
  seed_models/max_flow_test.cpp
  seed_models/paper_methods_test.cpp
  seed_models/t0_test.cpp
  milp/child_process_test.cpp
  milp/cbc_branch_and_cut_test.cpp
  exact/branch_and_bound_test.cpp
  exact/insertion_bound_test.cpp
  exact/coverage_test.cpp
  exact/shapes_exact_test.cpp
  exact/open_routes_test.cpp
  shapes/shapes_test.cpp
  fleet/fleet_test.cpp
  fleet/windows_test.cpp
)
target_include_directories(tspcn_tests PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tspcn_tests PRIVATE tspcn GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(tspcn_tests PRIVATE
  TSPCN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TSPCN_SHARED_DIR="${TSPCN_SHARED_DIR}"
  TSPCN_CBC_EXECUTABLE="${TSPCN_CBC_EXECUTABLE}")
gtest_discover_tests(tspcn_tests DISCOVERY_TIMEOUT 60)

add_test(NAME cli_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:tspcn_cli> ${TSPCN_SHARED_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/data)
