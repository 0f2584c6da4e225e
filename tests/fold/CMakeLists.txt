cf_add_module_test(fold
  bilinear_energy_test.cpp
  horn_fit_test.cpp
  crease_mesh_input_test.cpp
  crease_units_test.cpp
  fold_metrics_test.cpp
  fold_sequence_test.cpp
  fold_run_test.cpp
  fold_corpus_test.cpp
  primo_solver_test.cpp
  deform_cli_test.cpp
  deform_constraints_test.cpp
  demo_meshes_test.cpp
  scramble_test.cpp
  shape_edit_test.cpp
  triangle_mesh_file_test.cpp)
# deform_cli_test runs the tool and reads its JSON report.
target_link_libraries(fold_tests PRIVATE nlohmann_json::nlohmann_json)
if(TARGET curvefold-deform)
  add_dependencies(fold_tests curvefold-deform)
endif()
# fold_run_test runs curvefold-fold and reads its report.json.
target_link_libraries(fold_tests PRIVATE nlohmann_json::nlohmann_json)
if(TARGET curvefold-fold)
  add_dependencies(fold_tests curvefold-fold)
endif()
# fold_corpus_test meshes drawn patterns with curvefold-mesh first.
if(TARGET curvefold-mesh)
  add_dependencies(fold_tests curvefold-mesh)
endif()
# Benchmark against CGAL's Surface_mesh_deformation (scripts/bench deform);
# not a test, so it may see CGAL beside cf_fold.
find_package(CGAL QUIET)
if(CGAL_FOUND AND TARGET cf_fold)
  add_executable(curvefold-bench-deform bench_deform.cpp)
  target_link_libraries(curvefold-bench-deform PRIVATE cf_fold CGAL::CGAL Eigen3::Eigen cf_warnings)
  target_compile_definitions(curvefold-bench-deform PRIVATE CGAL_EIGEN3_ENABLED)
endif()
# The fold benchmark (scripts/bench fold), not a test.
add_executable(curvefold-bench-fold bench_fold.cpp)
target_link_libraries(curvefold-bench-fold PRIVATE cf_fold cf_warnings)
