# The native model format, the model loader dispatch and the OBJ writer.
# nlohmann_json: the error tests break valid documents field by field.
skinview_add_test(model_tests
  SOURCES native_format_test.cpp native_errors_test.cpp obj_writer_test.cpp gltf_models_test.cpp gltf_interpolation_test.cpp gltf_errors_test.cpp gltf_features_test.cpp
  LIBS engine skinview_test_support nlohmann_json::nlohmann_json fmt::fmt)
