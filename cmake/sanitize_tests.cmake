# What `make sanitize WITH_SERVICE=0` builds in the sanitizer tree: a quick check by hand of
# the tests with our own logic below the gRPC service (`make sanitize`, and CI, build the
# whole tree and run every test; fuzz/README.md lists the few left out):
# `sanitize-tests-core`: every engine unit test, the API model's unit tests (server/api),
# luxbound-ff end to end and the scene, OBJ, luxbound-ff and photometry fuzz targets on their
# corpora.
if(LUXBOUND_SANITIZE)
  get_property(engine_tests DIRECTORY ${PROJECT_SOURCE_DIR}/tests PROPERTY BUILDSYSTEM_TARGETS)
  add_custom_target(sanitize-tests-core)
  add_dependencies(sanitize-tests-core ${engine_tests}
    scene_json_test json_shape_test scene_validation_test scene_conversion_test
    result_conversion_test result_from_proto_test demo_scene_test text_escape_test
    lighting_requirements_test lighting_report_test
    obj_import_test luxbound_ff_test
    scene_json_fuzzer_replay obj_import_fuzzer_replay ff_request_fuzzer_replay
    intensity_distribution_test ies_parser_test ldt_parser_test photometric_summary_test
    luminous_opening_test
    photometry_fuzzer_replay)
endif()
