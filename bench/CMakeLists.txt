find_package(benchmark REQUIRED)
add_executable(optimizer_benchmark optimizer_benchmark.cpp)
target_include_directories(optimizer_benchmark PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(optimizer_benchmark PRIVATE tspcn benchmark::benchmark)
