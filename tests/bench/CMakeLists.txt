# Benchmarks and measurement tools: never registered with ctest (scripts/bench runs them).
find_package(benchmark REQUIRED)

add_executable(interlock_table2 table2.cpp)
target_link_libraries(interlock_table2 PRIVATE interlock_core)
target_compile_definitions(interlock_table2 PRIVATE INTERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
interlock_target_flags(interlock_table2)

add_executable(interlock_bench voxelize_bench.cpp interlock_bench.cpp)
target_link_libraries(interlock_bench PRIVATE interlock_core benchmark::benchmark)
target_compile_definitions(interlock_bench PRIVATE INTERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
interlock_target_flags(interlock_bench)

add_executable(interlock_extract_sweep extract_sweep.cpp)
target_link_libraries(interlock_extract_sweep PRIVATE interlock_core)
target_compile_definitions(interlock_extract_sweep PRIVATE INTERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
interlock_target_flags(interlock_extract_sweep)

add_executable(interlock_end_to_end end_to_end.cpp)
target_link_libraries(interlock_end_to_end PRIVATE interlock_core)
target_compile_definitions(interlock_end_to_end PRIVATE INTERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
interlock_target_flags(interlock_end_to_end)

add_executable(interlock_paper_table1 paper_table1.cpp)
target_link_libraries(interlock_paper_table1 PRIVATE interlock_core)
target_compile_definitions(interlock_paper_table1 PRIVATE INTERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
interlock_target_flags(interlock_paper_table1)
