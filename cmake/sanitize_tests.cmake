# `sanitize-tests`: what the sanitizer tree builds and ctest runs (`make sanitize`). A full
# second build of every target does not fit CI's time, so this is the part with our own
# logic and no process boundary: every engine unit test, the client library's unit tests,
# luxbound-ff end to end, the gRPC service in process, and the fuzz targets on their corpora.
# Not here: the render tests, the other service tests and the end-to-end tests of luxbound
# and luxbound-server (fuzz/README.md lists them).
if(LUXBOUND_SANITIZE)
  get_property(engine_tests DIRECTORY ${PROJECT_SOURCE_DIR}/tests PROPERTY BUILDSYSTEM_TARGETS)
  add_custom_target(sanitize-tests)
  add_dependencies(sanitize-tests ${engine_tests}
    scene_json_test json_shape_test scene_validation_test scene_conversion_test
    result_conversion_test result_from_proto_test demo_scene_test text_escape_test
    obj_import_test luxbound_ff_test lighting_analysis_service_test
    scene_json_fuzzer_replay obj_import_fuzzer_replay ff_request_fuzzer_replay
    service_request_fuzzer_replay)
endif()
