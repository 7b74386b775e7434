# Tests of server/render/ (one binary per source under test).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)  # decoding the maps back

function(luxbound_render_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE luxbound_render luxbound_engine PkgConfig::OIIO
                                        luxbound_flags GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/server
                                             ${PROJECT_SOURCE_DIR}/tests)
  luxbound_test_pch(${name} gtest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

luxbound_render_test(render_colour_scale_test colour_scale_test.cpp)
luxbound_render_test(render_nice_numbers_test nice_numbers_test.cpp)
luxbound_render_test(render_polygon_index_test polygon_index_test.cpp)
luxbound_render_test(render_smooth_field_test smooth_field_test.cpp)
luxbound_render_test(render_isolux_test isolux_test.cpp)
luxbound_render_test(render_plan_view_test plan_view_test.cpp)
luxbound_render_test(render_primary_rays_test primary_rays_test.cpp)
luxbound_render_test(render_camera_view_test camera_view_test.cpp)
luxbound_render_test(render_luminaire_outline_test luminaire_outline_test.cpp)
luxbound_render_test(render_map_request_test map_request_test.cpp)
luxbound_render_test(render_map_test render_map_test.cpp)
luxbound_render_test(render_map_picture_test render_map_picture_test.cpp)
