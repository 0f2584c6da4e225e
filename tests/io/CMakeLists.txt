cf_add_module_test(io
  exr_image_test.cpp
  fold_document_test.cpp
  json_test.cpp
  obj_file_test.cpp
  output_diff_test.cpp
  report_diff_test.cpp)
