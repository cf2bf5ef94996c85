# The tests, in tiers (included from CMakeLists.txt when CATKIN_ENABLE_TESTING).
# Tier 1: core gtests in test/unit/<module>/, one file per class, no ROS.
# Tier 2: interface rostests in test/ros/ with a real master and a real nodelet manager.
find_package(rostest REQUIRED)

# rf_unit_test(NAME MODULE LIBRARY...): test/unit/MODULE/NAME.cpp linked with the libraries.
function(rf_unit_test name module)
  catkin_add_gtest(${name} test/unit/${module}/${name}.cpp)
  target_link_libraries(${name} ${ARGN} gtest_main)
  target_compile_options(${name} PRIVATE ${RF_WARNINGS})
  target_include_directories(${name} PRIVATE test/unit/${module})
endfunction()

foreach(t test_windowed_statistics test_fusion_parameters test_inverse_variance_fusion test_estimators
          test_levels test_modality_channel test_fusion_core test_fusion_core_rules test_position_fusion)
  rf_unit_test(${t} fusion reliability_fusion_core)
endforeach()
rf_unit_test(test_robot_mode fusion reliability_fusion_simulation)
rf_unit_test(test_command_line io reliability_fusion_io)
rf_unit_test(test_replay io reliability_fusion_io)
target_include_directories(test_replay PRIVATE test/unit/fusion)
add_dependencies(test_replay replay)
target_compile_definitions(test_replay PRIVATE
  REPLAY_EXECUTABLE="$<TARGET_FILE:replay>" TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
foreach(t test_seeded_random test_simulated_modality test_scenario)
  rf_unit_test(${t} simulation reliability_fusion_simulation)
endforeach()
foreach(t test_metrics test_modality1_csv test_thesis_table test_experiment test_scenario_runs test_report
          test_evaluate_cli)
  rf_unit_test(${t} evaluation reliability_fusion_evaluation)
endforeach()
rf_unit_test(test_reliability_colour visualization reliability_fusion_visualization)
foreach(t test_person_detector test_ssd_detector test_camera_tracker test_full_scan_worker test_camera_scorer
          test_score_video)
  rf_unit_test(${t} camera reliability_fusion_camera)
endforeach()
foreach(t test_cloud_scorer test_cloud_steps test_cloud_tracker test_synthetic_scene test_cloud_files)
  rf_unit_test(${t} cloud reliability_fusion_cloud)
endforeach()

foreach(t test_planar_scan test_scan_segmentation test_segment_features test_leg_model test_leg_pairing
          test_scan_matcher test_background_map test_person_tracker test_laser_scorer test_synthetic_scan)
  catkin_add_gtest(laser_${t} test/unit/laser/${t}.cpp)
  target_link_libraries(laser_${t} reliability_fusion_laser gtest_main)
  target_compile_options(laser_${t} PRIVATE ${RF_WARNINGS})
  target_compile_definitions(laser_${t} PRIVATE
    LASER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data/laser"
    LASER_MODEL_YAML="${CMAKE_CURRENT_SOURCE_DIR}/config/laser_model.yaml")
endforeach()

# The offline tool on bags the test writes (rosbag C++ API, no master).
catkin_add_gtest(test_score_scans test/ros/test_score_scans.cpp)
target_link_libraries(test_score_scans reliability_fusion_laser ${catkin_LIBRARIES})
add_dependencies(test_score_scans score_scans)
target_compile_options(test_score_scans PRIVATE ${RF_WARNINGS})
target_compile_definitions(test_score_scans PRIVATE SCORE_SCANS_EXECUTABLE="$<TARGET_FILE:score_scans>")
catkin_add_gtest(test_score_clouds test/ros/test_score_clouds.cpp)
target_link_libraries(test_score_clouds reliability_fusion_cloud_ros ${catkin_LIBRARIES})
add_dependencies(test_score_clouds score_clouds)
target_compile_options(test_score_clouds PRIVATE ${RF_WARNINGS})
target_compile_definitions(test_score_clouds PRIVATE SCORE_CLOUDS_EXECUTABLE="$<TARGET_FILE:score_clouds>")
# The conversions and the serialized-message checks (no master).
catkin_add_gtest(test_conversions test/ros/test_conversions.cpp)
target_link_libraries(test_conversions reliability_fusion_cloud_ros ${catkin_LIBRARIES} gtest_main)
target_compile_options(test_conversions PRIVATE ${RF_WARNINGS})

# The camera wrapper's cv_bridge conversion (no master).
catkin_add_gtest(test_camera_image_conversion test/ros/test_camera_image_conversion.cpp)
target_link_libraries(test_camera_image_conversion reliability_fusion_camera_ros ${catkin_LIBRARIES} gtest_main)
add_dependencies(test_camera_image_conversion ${PROJECT_NAME}_generate_messages_cpp)
target_compile_options(test_camera_image_conversion PRIVATE ${RF_WARNINGS})

# rf_rostest(NAME LAUNCH LIBRARY...): test/ros/NAME.cpp run by test/ros/LAUNCH.
function(rf_rostest name launch)
  add_rostest_gtest(${name} test/ros/${launch} test/ros/${name}.cpp)
  target_link_libraries(${name} ${ARGN} ${catkin_LIBRARIES})
  add_dependencies(${name} ${PROJECT_NAME}_generate_messages_cpp reliability_fusion_nodelets)
  target_compile_options(${name} PRIVATE ${RF_WARNINGS})
endfunction()

rf_rostest(test_fusion_interfaces fusion_interfaces.test reliability_fusion_core)
add_dependencies(test_fusion_interfaces ${PROJECT_NAME}_gencfg)
add_dependencies(test_fusion_interfaces fusion_node)
target_compile_definitions(test_fusion_interfaces PRIVATE FUSION_NODE_EXECUTABLE="$<TARGET_FILE:fusion_node>")
rf_rostest(test_robot_scenarios robot_scenarios.test reliability_fusion_simulation)
rf_rostest(test_camera_scorer_interfaces camera_scorer.test reliability_fusion_camera ${OpenCV_LIBS})
add_dependencies(test_camera_scorer_interfaces camera_scorer_node)
rf_rostest(test_camera_zero_copy camera_zero_copy.test reliability_fusion_camera_ros reliability_fusion_cloud_ros)
rf_rostest(test_zero_copy_manager zero_copy_manager.test)
rf_rostest(test_markers markers.test)
rf_rostest(test_cloud_scorer_interfaces cloud_scorer.test reliability_fusion_cloud)
add_dependencies(test_cloud_scorer_interfaces cloud_scorer_node)
rf_rostest(test_crash_isolation crash_isolation.test reliability_fusion_cloud_ros)
add_dependencies(test_crash_isolation pipeline_manager)
rf_rostest(test_laser_scorer_interfaces laser_scorer.test reliability_fusion_laser)
add_dependencies(test_laser_scorer_interfaces laser_scorer_node)
