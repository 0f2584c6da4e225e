cf_add_module_test(io
  fold_document_test.cpp
  json_test.cpp
  obj_file_test.cpp
  output_diff_test.cpp)
