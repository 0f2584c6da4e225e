cmake_minimum_required(VERSION 3.25)
project(curvefold VERSION 0.1.0 LANGUAGES CXX)

# Release unless the caller asks otherwise: the solver and the path tracer are
# unusable at -O0 on the pattern sizes people actually fold.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Every target links this for its warnings; one place to change them.
add_library(cf_warnings INTERFACE)
# -Wno-restrict: GCC 12 false positive on std::string concatenation (GCC PR 105651).
target_compile_options(cf_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# CF_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on everything
# built (its own build folder, e.g. build-sanitize; .ci/run runs the tests so).
# CF_FUZZ: the libFuzzer targets in tests/fuzz (clang only, sanitized too;
# scripts/fuzz builds them in build-fuzz).
option(CF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CF_FUZZ "Build the libFuzzer targets (needs clang; implies the sanitizers)" OFF)
if(CF_SANITIZE OR CF_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CF_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link
                      -fsanitize-coverage-ignorelist=${CMAKE_SOURCE_DIR}/tests/fuzz/coverage-ignorelist.txt)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(GTest REQUIRED)

enable_testing()
include(GoogleTest)

# cf_add_module_test(<module> <sources...>): the one GoogleTest binary of a
# library module, registered with ctest. Tests run from the source tree's
# tests/<module>/ so they find the data kept beside them.
function(cf_add_module_test module)
  set(target ${module}_tests)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE cf_${module} GTest::gtest GTest::gtest_main cf_warnings)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # tool_run.h
  target_compile_definitions(${target} PRIVATE
    CF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CF_BINARY_DIR="${PROJECT_BINARY_DIR}"
    CF_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    CF_CORPUS_DIR="${PROJECT_SOURCE_DIR}/../shared/corpus")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/${module}
    DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
endfunction()

# Under CF_SANITIZE only: the module's tests but the slow ones (`slow`, a
# gtest filter such as "A.*:B.c") as one more test labelled sanitize, for a
# module whose whole suite takes too long under the sanitizers (.ci/run).
function(cf_add_sanitize_subset module slow)
  if(CF_SANITIZE)
    add_test(NAME ${module}.sanitize_subset COMMAND ${module}_tests "--gtest_filter=-${slow}"
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/${module})
    set_tests_properties(${module}.sanitize_subset PROPERTIES LABELS sanitize)
  endif()
endfunction()

# Libraries in pipeline order (primo under fold and deform), then the tools,
# then the tests and the benchmarks.
set(CF_MODULES util io pattern mesh primo fold deform render)
foreach(module ${CF_MODULES})
  add_subdirectory(lib/${module})
endforeach()
add_subdirectory(apps/common)
foreach(tool curvefold-mesh curvefold-fold curvefold-deform curvefold-render curvefold-diff curvefold-assemble)
  add_subdirectory(apps/${tool})
endforeach()
foreach(module ${CF_MODULES})
  add_subdirectory(tests/${module})
endforeach()
# Tests of the tools together: the job driver, the farm, the fold goldens.
add_subdirectory(tests/pipeline)
add_subdirectory(tests/goldens)
add_subdirectory(tests/reliability)
add_subdirectory(tests/bench)
if(CF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
