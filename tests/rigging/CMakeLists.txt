posable_add_test(rigging_tests
  SOURCES prepare_test.cpp sphere_quadric_test.cpp sphere_mesh_test.cpp skeleton_test.cpp
          heat_weights_test.cpp skin_test.cpp rig_test.cpp ray_scene_test.cpp shapes.cpp
  LIBS posable::rigging)
# The ray queries are the library's own, not its interface.
target_include_directories(rigging_tests PRIVATE ${PROJECT_SOURCE_DIR}/rigging/src)
# Its own executable: it replaces the global operator new to make allocations fail on purpose.
posable_add_test(rigging_oom_tests SOURCES out_of_memory_test.cpp shapes.cpp LIBS posable::rigging)
# Rig quality on built creatures and the sample models (tips, stability, visibility).
posable_add_test(rig_quality_tests
  SOURCES rig_quality_test.cpp inside_joints_test.cpp creatures.cpp rig_quality.cpp shapes.cpp
  LIBS posable::rigging posable::scene)
target_include_directories(rig_quality_tests PRIVATE ${PROJECT_SOURCE_DIR}/rigging/src)
