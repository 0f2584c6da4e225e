# The benchmarks of scripts/bench NAME: executables, not tests. Each measures
# its own baseline in the same run and ends with one JSON line. Their command
# lines are parsed and checked as the tools' are (cf_app: CLI11, option checks,
# the exit status), which bench.args_test holds them to.
add_executable(curvefold-bench-mesh bench_mesh.cpp)
target_include_directories(curvefold-bench-mesh PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesh)  # arc_pattern.h
target_link_libraries(curvefold-bench-mesh PRIVATE cf_mesh cf_fold cf_app cf_warnings)

add_executable(curvefold-bench-fold bench_fold.cpp)
target_include_directories(curvefold-bench-fold PRIVATE ${PROJECT_SOURCE_DIR}/tests/fold)  # fold_test_meshes.h
target_link_libraries(curvefold-bench-fold PRIVATE cf_fold cf_app cf_warnings)

# PriMo against CGAL's Surface_mesh_deformation (ARAP): the one place beside
# lib/mesh that sees CGAL.
find_package(CGAL REQUIRED)
add_executable(curvefold-bench-deform bench_deform.cpp)
target_link_libraries(curvefold-bench-deform PRIVATE cf_deform CGAL::CGAL Eigen3::Eigen cf_app cf_warnings)
target_compile_definitions(curvefold-bench-deform PRIVATE CGAL_EIGEN3_ENABLED)

add_executable(curvefold-bench-render bench_render.cpp)
target_include_directories(curvefold-bench-render PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)  # test_meshes.h
target_link_libraries(curvefold-bench-render PRIVATE cf_render TBB::tbb cf_app cf_warnings)

# Each bench's --help, an unknown option and bad values: exit 0 or 2 at once,
# nothing run. Quick; no benchmark is run.
add_test(NAME bench.args_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/args_test.sh)
set_tests_properties(bench.args_test PROPERTIES
  LABELS bench TIMEOUT 300
  ENVIRONMENT "CF_SOURCE_DIR=${PROJECT_SOURCE_DIR};CF_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
