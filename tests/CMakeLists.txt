find_package(GTest REQUIRED)
include(GoogleTest)

add_library(interlock_test_support STATIC support/fixtures.cpp)
target_include_directories(interlock_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(interlock_test_support PUBLIC interlock_core GTest::gtest)
target_compile_definitions(interlock_test_support PUBLIC
  INTERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INTERLOCK_BINARY="$<TARGET_FILE:interlock>")
interlock_target_flags(interlock_test_support)

# Unit tests: stages on constructed meshes, readers on files the tests write.
add_executable(interlock_unit_tests
  unit/load_mesh_test.cpp
  unit/readers_test.cpp
  unit/topology_test.cpp
  unit/sample_voxels_test.cpp
  unit/voxel_components_test.cpp
  unit/deform_fragments_test.cpp
  unit/split_long_edges_test.cpp
  unit/classify_voxels_test.cpp
  unit/choose_grid_test.cpp
  unit/mesh_saliency_test.cpp
  unit/verify_interlocking_test.cpp
  unit/material_boxes_test.cpp
  unit/assembly_steps_test.cpp
  unit/print_orientation_test.cpp
  unit/arrange_plates_test.cpp
  unit/render_preview_test.cpp
  unit/extract_parts_test.cpp
  unit/part_count_test.cpp
  unit/gather_base_test.cpp
  unit/move_check_test.cpp
  unit/attach_room_test.cpp
  unit/attach_move_blockers_test.cpp
  unit/attach_boundary_test.cpp
  unit/refine_seams_test.cpp
  unit/part_solids_test.cpp
  unit/output_test.cpp
  unit/csg_near_test.cpp
  unit/parallel_test.cpp
  unit/format_mm_test.cpp
  unit/remesh_test.cpp
  unit/deform_remesh_test.cpp)
target_link_libraries(interlock_unit_tests PRIVATE interlock_test_support interlock_cgal interlock_io GTest::gtest_main)
interlock_target_flags(interlock_unit_tests)
gtest_discover_tests(interlock_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Tests on the shared models and bad meshes (skip when ../shared is absent), and the CLI.
add_executable(interlock_data_tests
  data/models_test.cpp
  data/ray_parity_oracle_test.cpp
  data/voxelize_models_test.cpp
  data/saliency_models_test.cpp
  data/extract_models_test.cpp
  data/attach_models_test.cpp
  data/pipeline_models_test.cpp
  data/self_check_test.cpp
  cli/cli_test.cpp
  cli/verify_command_test.cpp
  cli/hostile_inputs_test.cpp
  cli/summary_text_test.cpp)
target_link_libraries(interlock_data_tests PRIVATE interlock_test_support interlock_cli interlock_cgal nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(interlock_data_tests interlock)
interlock_target_flags(interlock_data_tests)
gtest_discover_tests(interlock_data_tests PROPERTIES LABELS "data;cli" DISCOVERY_TIMEOUT 60)

# Library confinement: CGAL only in src/cgal, OpenMesh and tinygltf only in src/io.
add_test(NAME boundaries COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_boundaries ${PROJECT_SOURCE_DIR})
set_tests_properties(boundaries PROPERTIES LABELS unit)
