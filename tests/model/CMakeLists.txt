# The native model format, the model loader dispatch, the OBJ writer and the
# glTF importer (its limits and the files its URIs may reach included). Links
# engine_core alone (no Vulkan), so the sanitizer build runs it; the tests that
# run the skinview executable are in tests/app.
# nlohmann_json: the error tests break valid documents field by field.
skinview_add_test(model_tests
  SOURCES native_format_test.cpp native_errors_test.cpp obj_writer_test.cpp gltf_models_test.cpp gltf_interpolation_test.cpp gltf_errors_test.cpp gltf_features_test.cpp gltf_material_features_test.cpp gltf_morph_test.cpp
    gltf_skin_cases_test.cpp gltf_compression_test.cpp
    gltf_in_memory_test.cpp gltf_external_files_test.cpp gltf_limits_test.cpp x_import_test.cpp x_errors_test.cpp
  LIBS engine_core nlohmann_json::nlohmann_json fmt::fmt ZLIB::ZLIB)
