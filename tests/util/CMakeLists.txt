cf_add_module_test(util
  atomic_file_test.cpp
  depfile_test.cpp
  disjoint_sets_test.cpp
  number_format_test.cpp
  text_test.cpp)
