cmake_minimum_required(VERSION 3.10)
project(reliability_fusion)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)

  add_rostest_gtest(test_camera_scorer_interfaces test/camera_scorer.test test/test_camera_scorer_interfaces.cpp)
  target_link_libraries(test_camera_scorer_interfaces reliability_fusion_camera ${catkin_LIBRARIES} ${OpenCV_LIBS})
  add_dependencies(test_camera_scorer_interfaces ${PROJECT_NAME}_generate_messages_cpp reliability_fusion_nodelets
                   camera_scorer_node)
  add_rostest_gtest(test_camera_zero_copy test/camera_zero_copy.test test/test_camera_zero_copy.cpp)
  target_link_libraries(test_camera_zero_copy reliability_fusion_camera_ros reliability_fusion_cloud_ros ${catkin_LIBRARIES})
  # a test-only nodelet (test/test_nodelets.xml) that shows zero copy inside a real manager
  add_library(reliability_fusion_test_nodelets test/zero_copy_probe_nodelet.cpp)
  add_dependencies(reliability_fusion_test_nodelets ${PROJECT_NAME}_generate_messages_cpp)
  target_link_libraries(reliability_fusion_test_nodelets ${catkin_LIBRARIES})
  add_rostest_gtest(test_zero_copy_manager test/zero_copy_manager.test test/test_zero_copy_manager.cpp)
  target_link_libraries(test_zero_copy_manager ${catkin_LIBRARIES})
  add_dependencies(test_zero_copy_manager reliability_fusion_test_nodelets reliability_fusion_nodelets)
  add_rostest_gtest(test_markers test/markers.test test/test_markers.cpp)
  target_link_libraries(test_markers ${catkin_LIBRARIES})
  add_dependencies(test_markers ${PROJECT_NAME}_generate_messages_cpp reliability_fusion_nodelets)
  add_rostest_gtest(test_cloud_scorer_interfaces test/cloud_scorer.test test/test_cloud_scorer_interfaces.cpp)
  target_link_libraries(test_cloud_scorer_interfaces reliability_fusion_cloud ${catkin_LIBRARIES})
  add_dependencies(test_cloud_scorer_interfaces ${PROJECT_NAME}_generate_messages_cpp reliability_fusion_nodelets
                   cloud_scorer_node)
  foreach(t test_camera_scorer_interfaces test_camera_zero_copy test_cloud_scorer_interfaces test_zero_copy_manager
            reliability_fusion_test_nodelets test_markers)
    target_compile_options(${t} PRIVATE ${RF_WARNINGS})
  endforeach()
endif()
# Warnings for the project's own code; third-party headers are included as SYSTEM.
set(RF_WARNINGS -Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  roscpp visualization_msgs nodelet pluginlib std_msgs geometry_msgs diagnostic_msgs diagnostic_updater
  dynamic_reconfigure tf2 tf2_ros tf2_geometry_msgs tf2_eigen message_generation sensor_msgs image_transport
  image_geometry cv_bridge rosbag tf2_msgs)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc objdetect dnn imgcodecs videoio)
find_package(PCL REQUIRED COMPONENTS common filters segmentation search kdtree sample_consensus io)

add_message_files(FILES ModalityScore.msg ModalityState.msg FusedScore.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)
generate_dynamic_reconfigure_options(cfg/Fusion.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES reliability_fusion_core reliability_fusion_camera reliability_fusion_cloud reliability_fusion_ros
            reliability_fusion_camera_ros reliability_fusion_cloud_ros
  CATKIN_DEPENDS roscpp nodelet std_msgs geometry_msgs diagnostic_updater dynamic_reconfigure tf2_ros
                 message_runtime
  DEPENDS EIGEN3)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ---- ROS-free fusion core: standard library and Eigen only ---------------------------------
add_library(reliability_fusion_core
  src/core/windowed_statistics.cpp
  src/core/fusion_parameters.cpp
  src/core/fusion_core.cpp
  src/core/position_fusion.cpp
  src/core/csv.cpp
  src/core/replay.cpp
  src/core/evaluation.cpp
  src/core/reliability_colour.cpp)
target_include_directories(reliability_fusion_core SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS})
target_compile_options(reliability_fusion_core PRIVATE ${RF_WARNINGS})

# ---- ROS-free camera scorer: OpenCV only -------------------------------------------------------
add_library(reliability_fusion_camera
  src/camera/person_detector.cpp
  src/camera/person_tracker.cpp
  src/camera/camera_scorer.cpp
  src/camera/ssd_detector.cpp
  src/camera/score_video.cpp
  src/core/fusion_parameters.cpp)
# where scripts/install-deps puts the models: the workspace's models/ folder
get_filename_component(RF_MODEL_DIR "${CATKIN_DEVEL_PREFIX}/../models" ABSOLUTE)
target_compile_definitions(reliability_fusion_camera PRIVATE RF_MODEL_DIR="${RF_MODEL_DIR}")
target_include_directories(reliability_fusion_camera SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(reliability_fusion_camera ${OpenCV_LIBS})
target_compile_options(reliability_fusion_camera PRIVATE ${RF_WARNINGS} -Wno-deprecated-copy)

# ---- ROS-free point-cloud scorer: PCL inside src/cloud/cloud_scorer.cpp only --------------------
add_library(reliability_fusion_cloud
  src/cloud/cloud_scorer.cpp
  src/cloud/synthetic_scene.cpp
  src/core/fusion_parameters.cpp)
target_include_directories(reliability_fusion_cloud SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS})
target_include_directories(reliability_fusion_cloud SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(reliability_fusion_cloud PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(reliability_fusion_cloud ${PCL_LIBRARIES})
target_compile_options(reliability_fusion_cloud PRIVATE ${RF_WARNINGS})

add_executable(score_clouds src/tools/score_clouds_main.cpp)
target_include_directories(score_clouds SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(score_clouds reliability_fusion_cloud reliability_fusion_cloud_ros ${PCL_LIBRARIES}
  ${catkin_LIBRARIES})
add_dependencies(score_clouds ${PROJECT_NAME}_generate_messages_cpp)
target_compile_options(score_clouds PRIVATE ${RF_WARNINGS})

add_executable(make_demo_bag src/tools/make_demo_bag_main.cpp)
target_link_libraries(make_demo_bag reliability_fusion_cloud_ros ${catkin_LIBRARIES} ${OpenCV_LIBS})
add_dependencies(make_demo_bag ${PROJECT_NAME}_generate_messages_cpp)
target_compile_options(make_demo_bag PRIVATE ${RF_WARNINGS})

add_executable(score_video src/tools/score_video_main.cpp)
target_link_libraries(score_video reliability_fusion_camera)
target_compile_options(score_video PRIVATE ${RF_WARNINGS})

include(cmake/evaluation.cmake)

add_executable(replay src/tools/replay_main.cpp)
target_link_libraries(replay reliability_fusion_core)
target_compile_options(replay PRIVATE ${RF_WARNINGS})

# ---- ROS wrapper, nodelets and nodes ------------------------------------------------------
add_library(reliability_fusion_ros src/ros/fusion_ros.cpp src/ros/markers.cpp)
add_dependencies(reliability_fusion_ros ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
target_link_libraries(reliability_fusion_ros reliability_fusion_core ${catkin_LIBRARIES})
target_compile_options(reliability_fusion_ros PRIVATE ${RF_WARNINGS})

add_library(reliability_fusion_camera_ros src/ros/camera_scorer_ros.cpp)
add_dependencies(reliability_fusion_camera_ros ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(reliability_fusion_camera_ros reliability_fusion_camera ${catkin_LIBRARIES})
target_compile_options(reliability_fusion_camera_ros PRIVATE ${RF_WARNINGS})

add_library(reliability_fusion_cloud_ros src/ros/cloud_scorer_ros.cpp src/ros/conversions.cpp)
add_dependencies(reliability_fusion_cloud_ros ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(reliability_fusion_cloud_ros reliability_fusion_cloud ${catkin_LIBRARIES})
target_compile_options(reliability_fusion_cloud_ros PRIVATE ${RF_WARNINGS})

add_library(reliability_fusion_nodelets src/nodelets/fusion_nodelet.cpp src/nodelets/camera_scorer_nodelet.cpp
  src/nodelets/cloud_scorer_nodelet.cpp src/nodelets/reliability_markers_nodelet.cpp src/nodelets/score_simulator_nodelet.cpp)
target_link_libraries(reliability_fusion_nodelets reliability_fusion_ros reliability_fusion_camera_ros
  reliability_fusion_cloud_ros ${catkin_LIBRARIES})
target_compile_options(reliability_fusion_nodelets PRIVATE ${RF_WARNINGS})

add_executable(camera_scorer_node src/nodes/camera_scorer_node.cpp)
target_link_libraries(camera_scorer_node reliability_fusion_camera_ros ${catkin_LIBRARIES})
target_compile_options(camera_scorer_node PRIVATE ${RF_WARNINGS})

add_executable(cloud_scorer_node src/nodes/cloud_scorer_node.cpp)
target_link_libraries(cloud_scorer_node reliability_fusion_cloud_ros ${catkin_LIBRARIES})
target_compile_options(cloud_scorer_node PRIVATE ${RF_WARNINGS})

add_executable(fusion_node src/nodes/fusion_node.cpp)
target_link_libraries(fusion_node reliability_fusion_ros ${catkin_LIBRARIES})
target_compile_options(fusion_node PRIVATE ${RF_WARNINGS})

# ---- Benchmarks (built, not run by the tests: scripts/bench runs them) ------------------------
add_executable(fusion_benchmark bench/fusion_benchmark.cpp)
target_link_libraries(fusion_benchmark reliability_fusion_core)
target_compile_options(fusion_benchmark PRIVATE ${RF_WARNINGS})

add_executable(cloud_benchmark bench/cloud_benchmark.cpp)
target_link_libraries(cloud_benchmark reliability_fusion_cloud)
target_compile_options(cloud_benchmark PRIVATE ${RF_WARNINGS})

add_executable(camera_benchmark bench/camera_benchmark.cpp)
target_link_libraries(camera_benchmark reliability_fusion_camera)
target_compile_options(camera_benchmark PRIVATE ${RF_WARNINGS})

install(TARGETS reliability_fusion_core reliability_fusion_camera reliability_fusion_cloud reliability_fusion_ros
  reliability_fusion_camera_ros reliability_fusion_cloud_ros
  reliability_fusion_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS replay score_video score_clouds make_demo_bag evaluate fusion_node camera_scorer_node cloud_scorer_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/record_fused.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config rviz data DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---- Tests -----------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)

  # Tier 1: core gtests, one file per class.
  catkin_add_gtest(test_windowed_statistics test/test_windowed_statistics.cpp)
  target_link_libraries(test_windowed_statistics reliability_fusion_core)
  catkin_add_gtest(test_fusion_parameters test/test_fusion_parameters.cpp)
  target_link_libraries(test_fusion_parameters reliability_fusion_core)
  catkin_add_gtest(test_fusion_core test/test_fusion_core.cpp)
  target_link_libraries(test_fusion_core reliability_fusion_core)
  catkin_add_gtest(test_position_fusion test/test_position_fusion.cpp)
  target_link_libraries(test_position_fusion reliability_fusion_core)
  catkin_add_gtest(test_replay test/test_replay.cpp)
  target_link_libraries(test_replay reliability_fusion_core)
  add_dependencies(test_replay replay)
  target_compile_definitions(test_replay PRIVATE
    REPLAY_EXECUTABLE="$<TARGET_FILE:replay>" TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  foreach(t test_person_detector test_ssd_detector test_person_tracker test_camera_scorer)
    catkin_add_gtest(${t} test/${t}.cpp)
    target_link_libraries(${t} reliability_fusion_camera)
  endforeach()
  catkin_add_gtest(test_reliability_colour test/test_reliability_colour.cpp)
  target_link_libraries(test_reliability_colour reliability_fusion_core gtest_main)
  target_compile_options(test_reliability_colour PRIVATE ${RF_WARNINGS})
  foreach(t test_cloud_scorer test_synthetic_scene)
    catkin_add_gtest(${t} test/${t}.cpp)
    target_link_libraries(${t} reliability_fusion_cloud)
  endforeach()
  foreach(t test_windowed_statistics test_fusion_parameters test_fusion_core test_position_fusion test_replay
            test_person_detector test_ssd_detector test_person_tracker test_camera_scorer test_cloud_scorer
            test_synthetic_scene)
    target_compile_options(${t} PRIVATE ${RF_WARNINGS})
    target_link_libraries(${t} gtest_main)
  endforeach()

  # Tier 2: interface rostests with a real master and a real nodelet manager.
  add_rostest_gtest(test_fusion_interfaces test/fusion_interfaces.test test/test_fusion_interfaces.cpp)
  target_link_libraries(test_fusion_interfaces reliability_fusion_core ${catkin_LIBRARIES})
  add_dependencies(test_fusion_interfaces ${PROJECT_NAME}_generate_messages_cpp reliability_fusion_nodelets
                   fusion_node)
  target_compile_options(test_fusion_interfaces PRIVATE ${RF_WARNINGS})
  target_compile_definitions(test_fusion_interfaces PRIVATE FUSION_NODE_EXECUTABLE="$<TARGET_FILE:fusion_node>")

  add_rostest_gtest(test_camera_scorer_interfaces test/camera_scorer.test test/test_camera_scorer_interfaces.cpp)
  target_link_libraries(test_camera_scorer_interfaces reliability_fusion_camera ${catkin_LIBRARIES} ${OpenCV_LIBS})
  add_dependencies(test_camera_scorer_interfaces ${PROJECT_NAME}_generate_messages_cpp reliability_fusion_nodelets
                   camera_scorer_node)
  add_rostest_gtest(test_camera_zero_copy test/camera_zero_copy.test test/test_camera_zero_copy.cpp)
  target_link_libraries(test_camera_zero_copy reliability_fusion_camera_ros reliability_fusion_cloud_ros ${catkin_LIBRARIES})
  # a test-only nodelet (test/test_nodelets.xml) that shows zero copy inside a real manager
  add_library(reliability_fusion_test_nodelets test/zero_copy_probe_nodelet.cpp)
  add_dependencies(reliability_fusion_test_nodelets ${PROJECT_NAME}_generate_messages_cpp)
  target_link_libraries(reliability_fusion_test_nodelets ${catkin_LIBRARIES})
  add_rostest_gtest(test_zero_copy_manager test/zero_copy_manager.test test/test_zero_copy_manager.cpp)
  target_link_libraries(test_zero_copy_manager ${catkin_LIBRARIES})
  add_dependencies(test_zero_copy_manager reliability_fusion_test_nodelets reliability_fusion_nodelets)
  add_rostest_gtest(test_markers test/markers.test test/test_markers.cpp)
  target_link_libraries(test_markers ${catkin_LIBRARIES})
  add_dependencies(test_markers ${PROJECT_NAME}_generate_messages_cpp reliability_fusion_nodelets)
  add_rostest_gtest(test_cloud_scorer_interfaces test/cloud_scorer.test test/test_cloud_scorer_interfaces.cpp)
  target_link_libraries(test_cloud_scorer_interfaces reliability_fusion_cloud ${catkin_LIBRARIES})
  add_dependencies(test_cloud_scorer_interfaces ${PROJECT_NAME}_generate_messages_cpp reliability_fusion_nodelets
                   cloud_scorer_node)
  foreach(t test_camera_scorer_interfaces test_camera_zero_copy test_cloud_scorer_interfaces test_zero_copy_manager
            reliability_fusion_test_nodelets test_markers)
    target_compile_options(${t} PRIVATE ${RF_WARNINGS})
  endforeach()
endif()
