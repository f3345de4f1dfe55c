# libFuzzer harnesses, one per reader (clang only; scripts/fuzz builds and runs them).
# Only the io library and these harnesses are built: no CGAL translation unit is needed.
foreach(ext stl obj off ply glb gltf)
  add_executable(fuzz_read_${ext} read_mesh_fuzzer.cpp)
  target_compile_definitions(fuzz_read_${ext} PRIVATE FUZZ_EXT="${ext}")
  target_link_libraries(fuzz_read_${ext} PRIVATE interlock_io)
  target_compile_options(fuzz_read_${ext} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_read_${ext} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
