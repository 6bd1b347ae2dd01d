# rigkit_morph: selections and the operations on them (docs/ops.md).
add_library(rigkit_morph STATIC
  src/region.cpp
  src/selection.cpp
  src/set_members.cpp
  src/geometry_followers.cpp
  src/initial_stress_follower.cpp
  src/transform_selection.cpp
  src/card_delete.cpp
  src/remove_vital.cpp
  src/remove_parts.cpp
  src/seam.cpp
  src/cut.cpp
  src/insert.cpp
  src/rbf_interpolant.cpp
  src/rbf_nonrigid.cpp
  src/rbf.cpp
  src/ffd.cpp
  src/blend.cpp
  src/merge.cpp
  src/join.cpp
  src/detach.cpp
  src/quality_shape.cpp
  src/quality_materials.cpp
  src/quality.cpp
  src/quality_compare.cpp
  src/interference.cpp)
target_include_directories(rigkit_morph PUBLIC include PRIVATE src)
# Eigen: the sparse saddle solve of the RBF morph (rbf_interpolant.cpp).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
target_link_libraries(rigkit_morph PUBLIC rigkit_core PRIVATE rigkit_warnings)
target_link_libraries(rigkit_morph PRIVATE Eigen3::Eigen)
# FCL: broadphase trees and GJK/EPA for interference between parts (interference.cpp).
find_package(fcl REQUIRED)
target_link_libraries(rigkit_morph PRIVATE fcl)
