# CGAL lives only here (src/cgal), behind a CGAL-free header.
add_library(interlock_cgal STATIC cgal/surface_ops.cpp cgal/csg_corefine.cpp cgal/csg_nef.cpp)
set_target_properties(interlock_cgal PROPERTIES INTERLOCK_CGAL TRUE)
target_include_directories(interlock_cgal PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(interlock_cgal PRIVATE CGAL::CGAL)
# GCC 12 at -O2 reports a false -Wmaybe-uninitialized inside CGAL 5.5's
# self_intersections.h (instantiated by corefinement with throw_on_self_intersection);
# -Werror would turn a library false positive into a broken build.
set_source_files_properties(cgal/csg_corefine.cpp cgal/csg_nef.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
# Exact kernels crawl without optimisation; keep this target at -O2 in every build type.
target_compile_options(interlock_cgal PRIVATE -O2)
interlock_target_flags(interlock_cgal)

# OpenMesh and tinygltf live only here (src/io).
add_library(interlock_io STATIC io/openmesh_reader.cpp io/gltf_reader.cpp io/read_mesh_file.cpp
  io/format_precheck.cpp io/obj_reader.cpp io/ply_reader.cpp io/stl_binary_reader.cpp io/three_mf.cpp io/write_glb.cpp io/write_png.cpp io/write_stl.cpp)
target_include_directories(interlock_io PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(interlock_io PRIVATE OpenMeshCore TinyGLTF::TinyGLTF lib3mf::lib3mf PNG::PNG)
interlock_target_flags(interlock_io)

add_library(interlock_core STATIC
  mesh.cpp
  printers.cpp
  assert_fail.cpp
  detail/mesh_topology.cpp
  detail/weld_vertices.cpp
  detail/split_long_edges.cpp
  detail/ray_parity.cpp
  detail/voxel_components.cpp
  detail/mean_curvature.cpp
  detail/box_union_mesh.cpp
  detail/gaussian_sums.cpp
  detail/sha256.cpp
  stages/output_folder.cpp
  stages/part_solids.cpp
  stages/cut_parts.cpp
  stages/mesh_saliency.cpp
  stages/saliency_graph.cpp
  verify/verify_interlocking.cpp
  stages/extract_parts.cpp
  stages/gather_base.cpp
  stages/extractor_box.cpp
  stages/extractor_connect.cpp
  stages/extractor_grow.cpp
  stages/extractor_pieces.cpp
  stages/balance_parts.cpp
  stages/move_check.cpp
  stages/assembly_file.cpp
  stages/arrange_plates.cpp
  stages/assembly_steps.cpp
  stages/print_orientation.cpp
  stages/render_preview.cpp
  stages/attach_boundary.cpp
  stages/attach_room.cpp
  stages/attach_move_blockers.cpp
  stages/refine_seams.cpp
  stages/deform_fragments.cpp
  stages/deform_remesh.cpp
  stages/sample_voxels.cpp
  stages/material_boxes.cpp
  stages/part_count_bound.cpp
  stages/choose_grid.cpp
  stages/classify_voxels.cpp
  stages/load_mesh.cpp
  stages/mesh_report_json.cpp
  stages/dump_voxels.cpp
  input_solids.cpp
  pipeline.cpp
  part_count.cpp
  pipeline_geometry.cpp
  pipeline_parts.cpp
  pipeline_write.cpp
  pipeline_report_json.cpp)
target_include_directories(interlock_core PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(interlock_core PUBLIC Threads::Threads
  PRIVATE interlock_io interlock_cgal nlohmann_json::nlohmann_json nanoflann::nanoflann)
interlock_target_flags(interlock_core)

add_library(interlock_cli STATIC cli/parse_args.cpp cli/help_text.cpp cli/print_report.cpp cli/verify_command.cpp)
target_include_directories(interlock_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(interlock_cli PUBLIC interlock_core PRIVATE CLI11::CLI11)
interlock_target_flags(interlock_cli)

add_executable(interlock cli/main.cpp)
target_link_libraries(interlock PRIVATE interlock_cli)
interlock_target_flags(interlock)
install(TARGETS interlock RUNTIME DESTINATION bin)
target_compile_definitions(interlock PRIVATE INTERLOCK_VERSION="${PROJECT_VERSION}")
