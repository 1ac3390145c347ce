add_executable(test_sim seed_test.cpp symbolic_world_test.cpp episode_test.cpp episode_batch_test.cpp trace_episode_test.cpp long_episode_test.cpp
                        motion_profile_test.cpp scene_pose_test.cpp)
target_link_libraries(test_sim PRIVATE btforge_sim GTest::gtest_main)
target_compile_definitions(test_sim PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_sim TEST_PREFIX "sim.")
