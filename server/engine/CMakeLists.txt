# The radiosity engine: a plain C++ library, no gRPC or protobuf (ARCHITECTURE.md).
add_library(luxbound_engine
  src/math/polygon.cpp
  src/formfactor/point_form_factor.cpp
  src/formfactor/point_moment.cpp
  src/math/dilogarithm.cpp
  src/formfactor/tangent_frame.cpp
  src/math/convex2d.cpp
  src/math/polygon_distance.cpp
  src/math/sah_split.cpp
  src/bounds/tangent_lp.cpp
  src/bounds/kernel_bound.cpp
  src/bounds/kernel_derivatives.cpp
  src/bounds/geometric_bound.cpp
  src/bounds/form_factor_bounds.cpp
  src/bounds/cluster_transfer_bound.cpp
  src/visibility/shaft.cpp
  src/visibility/occluder_bvh.cpp
  src/visibility/point_occlusion.cpp
  src/visibility/element_occlusion.cpp
  src/visibility/embree_polygon_scene.cpp
  src/visibility/ray_scene.cpp
  src/visibility/scene_closure.cpp
  src/hierarchy/element_tree.cpp
  src/hierarchy/normal_cone.cpp
  src/hierarchy/cluster_tree.cpp
  src/luminaire/luminaire_geometry.cpp
  src/luminaire/segment_visibility.cpp
  src/luminaire/direct_light.cpp
  src/luminaire/area_direct_light.cpp
  src/luminaire/opening_pieces.cpp
  src/luminaire/area_opening_check.cpp
  src/solve/knapsack.cpp
  src/solve/cluster_walk.cpp
  src/solve/leaf_gathering.cpp
  src/solve/linear_field.cpp
  src/solve/element_grid.cpp
  src/solve/residual_scheme.cpp
  src/solve/solver.cpp
)
target_include_directories(luxbound_engine PUBLIC include PRIVATE .)
find_package(TBB REQUIRED)
target_link_libraries(luxbound_engine
  PUBLIC luxbound_photometry absl::status absl::statusor absl::strings absl::str_format
  PRIVATE TBB::tbb luxbound_flags)
# Ray queries of the occluders (src/visibility/ray_scene.h); Embree stays out of public headers.
find_package(embree 3 REQUIRED)
target_link_libraries(luxbound_engine PRIVATE embree)
