# primo: the PriMo solver (rigid prisms coupled by their side patches). Knows
# prisms and rigid units, not creases or handles. Only this module and deform
# see OpenMesh; only this one sees CHOLMOD.
find_package(OpenMesh REQUIRED)

# SuiteSparse 5 on Debian ships no CMake config: find CHOLMOD by hand, and link
# OpenBLAS (not the reference BLAS) for its supernodal kernels.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
foreach(lib amd camd colamd ccolamd suitesparseconfig)
  find_library(SS_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND CHOLMOD_DEPS ${SS_${lib}_LIBRARY})
endforeach()
find_library(OPENBLAS_LIBRARY NAMES openblas REQUIRED)
find_library(LAPACK_LIBRARY NAMES lapack REQUIRED)

add_library(cf_primo STATIC
  anderson_history.cpp
  bilinear_energy.cpp
  horn_fit.cpp
  mesh_topology.cpp
  primo_anderson.cpp
  primo_consensus_restart.cpp
  primo_corrected_step.cpp
  primo_local_steps.cpp
  primo_quasi_newton.cpp
  primo_rest_geometry.cpp
  primo_setup.cpp
  primo_solve.cpp
  primo_solver.cpp
  primo_system.cpp
  primo_truncated_newton.cpp
  secant_history.cpp
  serial_openmp.cpp
  truncated_newton.cpp)
target_include_directories(cf_primo PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_include_directories(cf_primo SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(cf_primo
  PUBLIC cf_io cf_util Eigen3::Eigen
  PRIVATE OpenMeshCore TBB::tbb
          ${CHOLMOD_LIBRARY} ${CHOLMOD_DEPS} ${LAPACK_LIBRARY} ${OPENBLAS_LIBRARY} cf_warnings)
# OpenMesh's headers need this to avoid M_PI clashes.
target_compile_definitions(cf_primo PRIVATE _USE_MATH_DEFINES)
