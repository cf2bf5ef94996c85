# The 2-D laser modality of issue 12: the ROS-free core (std + Eigen), its ROS wrapper, the
# nodelet (built into reliability_fusion_nodelets, see nodelet_plugins.xml), the node, the
# score_scans tool, the benchmark and the tests. Included at the end of CMakeLists.txt, after the
# targets it extends (reliability_fusion_core, reliability_fusion_nodelets).

# ---- ROS-free laser scorer: standard library and Eigen only ------------------------------------
add_library(reliability_fusion_laser
  src/laser/planar_scan.cpp
  src/laser/scan_segmentation.cpp
  src/laser/segment_features.cpp
  src/laser/leg_model.cpp
  src/laser/leg_pairing.cpp
  src/laser/scan_matcher.cpp
  src/laser/person_tracker.cpp
  src/laser/laser_scorer.cpp
  src/laser/synthetic_scan.cpp)
target_include_directories(reliability_fusion_laser SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS})
target_link_libraries(reliability_fusion_laser reliability_fusion_core)
target_compile_options(reliability_fusion_laser PRIVATE ${RF_WARNINGS})

# ---- ROS wrapper, nodelet, node, tool ---------------------------------------------------------
add_library(reliability_fusion_laser_ros src/ros/laser_scorer_ros.cpp)
add_dependencies(reliability_fusion_laser_ros ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(reliability_fusion_laser_ros reliability_fusion_laser ${catkin_LIBRARIES})
target_compile_options(reliability_fusion_laser_ros PRIVATE ${RF_WARNINGS})

target_sources(reliability_fusion_nodelets PRIVATE src/nodelets/laser_scorer_nodelet.cpp)
target_link_libraries(reliability_fusion_nodelets reliability_fusion_laser_ros)

add_executable(laser_scorer_node src/nodes/laser_scorer_node.cpp)
target_link_libraries(laser_scorer_node reliability_fusion_laser_ros ${catkin_LIBRARIES})
target_compile_options(laser_scorer_node PRIVATE ${RF_WARNINGS})

add_executable(score_scans src/tools/score_scans_main.cpp)
target_link_libraries(score_scans reliability_fusion_laser_ros ${catkin_LIBRARIES})
add_dependencies(score_scans ${PROJECT_NAME}_generate_messages_cpp)
target_compile_options(score_scans PRIVATE ${RF_WARNINGS})

# ---- Benchmark (built, not run by the tests: scripts/bench runs it) ---------------------------
add_executable(laser_benchmark bench/laser_benchmark.cpp)
target_link_libraries(laser_benchmark reliability_fusion_laser)
target_compile_options(laser_benchmark PRIVATE ${RF_WARNINGS})

install(TARGETS reliability_fusion_laser reliability_fusion_laser_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS laser_scorer_node score_scans RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---- Tests -------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  # Tier 1: core gtests, one file per class, on scans the tests generate and a small BSD-3 fixture.
  foreach(t test_planar_scan test_scan_segmentation test_segment_features test_leg_model test_leg_pairing
            test_scan_matcher test_person_tracker test_laser_scorer test_synthetic_scan)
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

  # Tier 2: the nodelet in a real manager and the node, real master.
  add_rostest_gtest(test_laser_scorer_interfaces test/ros/laser_scorer.test test/ros/test_laser_scorer_interfaces.cpp)
  target_link_libraries(test_laser_scorer_interfaces reliability_fusion_laser ${catkin_LIBRARIES})
  add_dependencies(test_laser_scorer_interfaces ${PROJECT_NAME}_generate_messages_cpp reliability_fusion_nodelets
                   laser_scorer_node)
  target_compile_options(test_laser_scorer_interfaces PRIVATE ${RF_WARNINGS})
endif()
