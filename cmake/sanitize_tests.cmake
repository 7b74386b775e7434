# What the sanitizer tree builds and ctest runs (`make sanitize`). A second build of every
# target does not fit CI's time, so these are the tests with our own logic and no process
# boundary (fuzz/README.md lists what is left out):
# - `sanitize-tests-core`: every engine unit test, the API model's unit tests (server/api),
#   luxbound-ff end to end and the scene, OBJ and luxbound-ff fuzz targets on their corpora;
# - `sanitize-tests`: those, and the gRPC service in process (the in-process service test
#   and the service fuzz target on its corpus), which add the service and render libraries:
#   about 44% of the tree's build time.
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
  add_custom_target(sanitize-tests)
  add_dependencies(sanitize-tests sanitize-tests-core lighting_analysis_service_test
                   service_request_fuzzer_replay)
endif()
