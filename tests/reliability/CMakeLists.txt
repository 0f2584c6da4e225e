# Whole-pipeline reliability: every reader and tool on bad input, the fuzz
# findings replayed, killed runs resumed, outputs equal across runs and
# thread counts. Labelled "reliability"; every test is small enough for
# scripts/test.
add_executable(reliability_tests
  bad_input_test.cpp
  determinism_test.cpp
  fuzz_regression_test.cpp
  killed_run_test.cpp)
target_link_libraries(reliability_tests PRIVATE cf_pattern cf_io cf_render cf_util nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main cf_warnings)
target_include_directories(reliability_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(reliability_tests PRIVATE
  CF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CF_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  CF_CORPUS_DIR="${PROJECT_SOURCE_DIR}/../shared/corpus")
set_target_properties(reliability_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(reliability_tests curvefold-mesh curvefold-fold curvefold-deform curvefold-render curvefold-diff)
gtest_discover_tests(reliability_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/reliability
  DISCOVERY_TIMEOUT 60 PROPERTIES LABELS reliability)
