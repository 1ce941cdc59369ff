# libFuzzer targets for every reader (docs/hardening.md). They need a build of their own, with clang
# and the library instrumented (TSPCN_FUZZ adds -fsanitize=fuzzer-no-link,address,undefined):
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DTSPCN_FUZZ=ON -DTSPCN_PYTHON=OFF \
#         -DTSPCN_BUILD_TESTS=OFF -DTSPCN_BUILD_BENCHMARKS=OFF && cmake --build build-fuzz -j2
foreach(reader instance_reader problem_reader solution_reader)
  add_executable(fuzz_${reader} ${reader}_fuzzer.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE tspcn)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
