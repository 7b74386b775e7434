find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per source under test, mirroring server/engine/src.
function(luxbound_test name src)
  add_executable(${name} ${src} ${ARGN})
  target_link_libraries(${name} PRIVATE luxbound_engine luxbound_flags GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/server/engine
                                             ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

luxbound_test(polygon_test engine/math/polygon_test.cpp)
luxbound_test(polygon_clip_test engine/math/polygon_clip_test.cpp)
luxbound_test(polygon_distance_test engine/math/polygon_distance_test.cpp)
luxbound_test(convex2d_test engine/math/convex2d_test.cpp)
luxbound_test(gauss_legendre_test engine/math/gauss_legendre_test.cpp)
luxbound_test(edge_moments_test engine/formfactor/edge_moments_test.cpp)
luxbound_test(tangent_frame_test engine/formfactor/tangent_frame_test.cpp)
luxbound_test(point_form_factor_test engine/formfactor/point_form_factor_test.cpp)
luxbound_test(tangent_lp_test engine/bounds/tangent_lp_test.cpp)
luxbound_test(kernel_bound_test engine/bounds/kernel_bound_test.cpp)
luxbound_test(geometric_bound_test engine/bounds/geometric_bound_test.cpp)
luxbound_test(form_factor_bounds_test engine/bounds/form_factor_bounds_test.cpp)
luxbound_test(shaft_test engine/visibility/shaft_test.cpp)
luxbound_test(element_occlusion_test engine/visibility/element_occlusion_test.cpp)
luxbound_test(point_occlusion_test engine/visibility/point_occlusion_test.cpp)
find_package(embree 3 REQUIRED)  # imported targets are directory-scoped
luxbound_test(embree_polygon_scene_test engine/visibility/embree_polygon_scene_test.cpp)
luxbound_test(ray_scene_test engine/visibility/ray_scene_test.cpp)
target_link_libraries(ray_scene_test PRIVATE embree)
luxbound_test(shaft_rays_test engine/visibility/shaft_rays_test.cpp)
target_link_libraries(shaft_rays_test PRIVATE embree)
luxbound_test(element_tree_test engine/hierarchy/element_tree_test.cpp)
luxbound_test(knapsack_test engine/solve/knapsack_test.cpp)
luxbound_test(leaf_gathering_test engine/solve/leaf_gathering_test.cpp)
luxbound_test(solver_test engine/solve/solver_test.cpp)
luxbound_test(meets_targets_test engine/solve/meets_targets_test.cpp)
luxbound_test(solver_hard_cases_test engine/solve/solver_hard_cases_test.cpp)
luxbound_test(bound_validity_sweep_test engine/bounds/bound_validity_sweep_test.cpp)
luxbound_test(concavity_counterexample_test engine/bounds/concavity_counterexample_test.cpp)

add_subdirectory(tools)
add_subdirectory(render)
add_subdirectory(client)
add_subdirectory(service)

# The solver against the shared reference scenes (reads them through the client library).
add_executable(cornell_reference_test engine/solve/cornell_reference_test.cpp)
target_link_libraries(cornell_reference_test PRIVATE luxbound_client_core luxbound_engine
                                                     luxbound_flags GTest::gtest_main)
target_compile_definitions(cornell_reference_test
                           PRIVATE LUXBOUND_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
gtest_discover_tests(cornell_reference_test DISCOVERY_TIMEOUT 60)
