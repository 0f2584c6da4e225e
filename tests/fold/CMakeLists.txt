cf_add_module_test(fold
  fold_mesh_test.cpp
  crease_units_test.cpp
  fold_metrics_test.cpp
  fold_sequence_test.cpp
  fold_run_test.cpp
  fold_corpus_test.cpp
  fold_fidelity_test.cpp)
# fold_run_test runs curvefold-fold and reads its report.json; fold_corpus_test
# meshes drawn patterns with curvefold-mesh first.
target_link_libraries(fold_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(fold_tests curvefold-fold curvefold-mesh)
