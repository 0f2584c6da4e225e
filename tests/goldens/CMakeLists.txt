# goldens: small folds compared with curvefold-diff against the files kept
# here (scripts/update-goldens writes them; goldens.sh says what and the
# tolerances), and a perturbed fold that they must catch.
foreach(name curved-crease curved-pleat)
  add_test(NAME goldens.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.sh ${name})
  set_tests_properties(goldens.${name} PROPERTIES LABELS goldens TIMEOUT 300
    ENVIRONMENT "CF_SOURCE_DIR=${PROJECT_SOURCE_DIR};CF_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
endforeach()
add_test(NAME goldens.perturbed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/perturbed_test.sh)
set_tests_properties(goldens.perturbed PROPERTIES LABELS goldens TIMEOUT 300
  ENVIRONMENT "CF_SOURCE_DIR=${PROJECT_SOURCE_DIR};CF_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
