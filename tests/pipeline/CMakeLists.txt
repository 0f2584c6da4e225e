# pipeline: the job driver (scripts/curvefold-make), tiles, a real local Slurm
# cluster running a job. Shell tests that run the built tools, each in its own
# folder (test_lib.sh).
set(CF_PIPELINE_TESTS driver_test incremental_test kill_test paths_test tiles_test slurm_test)
foreach(t ${CF_PIPELINE_TESTS})
  add_test(NAME pipeline.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh)
  set_tests_properties(pipeline.${t} PROPERTIES
    LABELS pipeline TIMEOUT 600
    ENVIRONMENT "CF_SOURCE_DIR=${PROJECT_SOURCE_DIR};CF_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
endforeach()
set_tests_properties(pipeline.slurm_test PROPERTIES LABELS "pipeline;slurm")
