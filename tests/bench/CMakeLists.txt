# Benchmarks and measurement tools: never registered with ctest (scripts/bench runs them).
find_package(benchmark REQUIRED)

# A measurement tool: one source, the core library, the source dir to find ../shared.
function(interlock_bench_tool name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE interlock_core)
  target_compile_definitions(${name} PRIVATE INTERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  interlock_target_flags(${name})
endfunction()

interlock_bench_tool(interlock_table2 table2.cpp)
target_include_directories(interlock_table2 PRIVATE ${PROJECT_SOURCE_DIR}/src)  # cgal/surface_ops.h: the deviation

add_executable(interlock_bench voxelize_bench.cpp interlock_bench.cpp)
target_link_libraries(interlock_bench PRIVATE interlock_core benchmark::benchmark)
target_compile_definitions(interlock_bench PRIVATE INTERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(interlock_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)  # stages' window covers
interlock_target_flags(interlock_bench)

interlock_bench_tool(interlock_extract_sweep extract_sweep.cpp)

interlock_bench_tool(interlock_end_to_end end_to_end.cpp)

interlock_bench_tool(interlock_paper_table1 paper_table1.cpp)

interlock_bench_tool(interlock_refine_mesh refine_mesh.cpp)
interlock_bench_tool(interlock_tight_sweep tight_sweep.cpp)
