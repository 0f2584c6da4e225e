# fold: curved folding on the PriMo solver: mesh.fold in, creases grouped into
# rigid units, the step-by-step sequence, its figures and files.
add_library(cf_fold STATIC
  fold_mesh.cpp
  crease_lines.cpp
  crease_units.cpp
  fold_metrics.cpp
  fold_outcome.cpp
  fold_state.cpp
  step_files.cpp
  fold_report.cpp
  fold_run.cpp
  fold_schedule.cpp
  drawn_vertices.cpp
  line_sets.cpp
  free_drive.cpp
  unit_motions.cpp
  step_predictor.cpp
  step_iterations.cpp
  mean_hold.cpp
  edge_caps.cpp
  fold_sequence.cpp)
target_include_directories(cf_fold PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(cf_fold
  PUBLIC cf_primo cf_io cf_util Eigen3::Eigen
  PRIVATE cf_warnings)
