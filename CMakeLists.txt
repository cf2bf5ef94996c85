cmake_minimum_required(VERSION 3.10)
project(reliability_fusion)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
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
  LIBRARIES reliability_fusion_core reliability_fusion_io reliability_fusion_simulation
            reliability_fusion_evaluation reliability_fusion_visualization reliability_fusion_camera
            reliability_fusion_cloud reliability_fusion_laser reliability_fusion_ros reliability_fusion_camera_ros
            reliability_fusion_cloud_ros reliability_fusion_laser_ros
  CATKIN_DEPENDS roscpp nodelet std_msgs geometry_msgs diagnostic_updater dynamic_reconfigure tf2_ros
                 message_runtime
  DEPENDS EIGEN3)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# One block per library; every library of the ROS-free core depends on the standard library and
# Eigen only, plus OpenCV (camera) or PCL (cloud). The layout is docs/architecture.md.

# ---- fusion: windowed statistics, the equations, both estimators, the timing rule ---------------
add_library(reliability_fusion_core
  src/fusion/windowed_statistics.cpp
  src/fusion/inverse_variance_fusion.cpp
  src/fusion/estimators.cpp
  src/fusion/fusion_parameters.cpp
  src/fusion/levels.cpp
  src/fusion/modality_channel.cpp
  src/fusion/position_fusion.cpp
  src/fusion/fusion_core.cpp)
target_include_directories(reliability_fusion_core SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS})
target_compile_options(reliability_fusion_core PRIVATE ${RF_WARNINGS})

# ---- io: CSV, the command line of the tools, replay ------------------------------------------
add_library(reliability_fusion_io src/io/csv.cpp src/io/command_line.cpp src/io/replay.cpp)
target_link_libraries(reliability_fusion_io reliability_fusion_core)
target_compile_options(reliability_fusion_io PRIVATE ${RF_WARNINGS})

# ---- simulation: seeded random numbers, the simulated modality, the robot scenario suite --------
add_library(reliability_fusion_simulation src/simulation/seeded_random.cpp src/simulation/simulated_modality.cpp
  src/simulation/scenario.cpp)
target_link_libraries(reliability_fusion_simulation reliability_fusion_core)
target_compile_options(reliability_fusion_simulation PRIVATE ${RF_WARNINGS})

# ---- evaluation: metrics, the thesis' table (data/), the experiment, the scenario runs, the report --
add_library(reliability_fusion_evaluation
  src/evaluation/metrics.cpp
  src/evaluation/modality1_csv.cpp
  src/evaluation/thesis_table.cpp
  src/evaluation/experiment.cpp
  src/evaluation/scenario_runs.cpp
  src/evaluation/report_format.cpp
  src/evaluation/report_tables.cpp
  src/evaluation/report_claims.cpp
  src/evaluation/report_robot.cpp
  src/evaluation/report_csv.cpp
  src/evaluation/evaluate_cli.cpp)
target_link_libraries(reliability_fusion_evaluation reliability_fusion_simulation reliability_fusion_io)
target_compile_options(reliability_fusion_evaluation PRIVATE ${RF_WARNINGS})
# Where `evaluate` finds the thesis' data files by default (the source tree first, then the install space).
target_compile_definitions(reliability_fusion_evaluation PRIVATE
  RF_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RF_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/data")

# ---- visualization: the reliability colour map (ROS-free) -------------------------------------
add_library(reliability_fusion_visualization src/visualization/reliability_colour.cpp)
target_compile_options(reliability_fusion_visualization PRIVATE ${RF_WARNINGS})

# ---- camera scorer: OpenCV only ---------------------------------------------------------------
add_library(reliability_fusion_camera
  src/camera/person_detector.cpp
  src/camera/camera_tracker.cpp
  src/camera/full_scan_worker.cpp
  src/camera/camera_scorer.cpp
  src/camera/ssd_detector.cpp
  src/camera/image_files.cpp
  src/camera/score_video.cpp)
# where scripts/install-deps puts the models: the workspace's models/ folder
get_filename_component(RF_MODEL_DIR "${CATKIN_DEVEL_PREFIX}/../models" ABSOLUTE)
target_compile_definitions(reliability_fusion_camera PRIVATE RF_MODEL_DIR="${RF_MODEL_DIR}")
target_include_directories(reliability_fusion_camera SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(reliability_fusion_camera reliability_fusion_io ${OpenCV_LIBS})
target_compile_options(reliability_fusion_camera PRIVATE ${RF_WARNINGS} -Wno-deprecated-copy)

# ---- cloud scorer: PCL inside src/cloud/pcl_backend.cpp only (and cloud_files.cpp's PCD reader) ----
add_library(reliability_fusion_cloud
  src/cloud/cloud_parameters.cpp
  src/cloud/pcl_backend.cpp
  src/cloud/ground.cpp
  src/cloud/clustering.cpp
  src/cloud/cluster_splitting.cpp
  src/cloud/person_features.cpp
  src/cloud/visibility.cpp
  src/cloud/cloud_tracker.cpp
  src/cloud/cloud_scorer.cpp
  src/cloud/cloud_files.cpp
  src/cloud/synthetic_scene.cpp)
target_include_directories(reliability_fusion_cloud SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS})
target_include_directories(reliability_fusion_cloud SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(reliability_fusion_cloud PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(reliability_fusion_cloud ${PCL_LIBRARIES})
target_compile_options(reliability_fusion_cloud PRIVATE ${RF_WARNINGS})

# ---- laser scorer: standard library and Eigen only ------------------------------------------------
add_library(reliability_fusion_laser
  src/laser/planar_scan.cpp
  src/laser/scan_segmentation.cpp
  src/laser/segment_features.cpp
  src/laser/leg_model.cpp
  src/laser/leg_pairing.cpp
  src/laser/scan_matcher.cpp
  src/laser/background_map.cpp
  src/laser/person_tracker.cpp
  src/laser/laser_scorer.cpp
  src/laser/synthetic_scan.cpp)
target_include_directories(reliability_fusion_laser SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS})
target_link_libraries(reliability_fusion_laser reliability_fusion_io)
target_compile_options(reliability_fusion_laser PRIVATE ${RF_WARNINGS})

# ---- ROS: wrappers, conversions, nodelets, nodes -------------------------------------------------
add_library(reliability_fusion_ros src/ros/parameters.cpp src/ros/fusion_conversions.cpp src/ros/fusion_ros.cpp
  src/ros/scorer_ros_common.cpp
  src/ros/markers.cpp src/ros/bag_check.cpp)
add_dependencies(reliability_fusion_ros ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
target_link_libraries(reliability_fusion_ros reliability_fusion_core reliability_fusion_visualization
  ${catkin_LIBRARIES} bz2)
target_compile_options(reliability_fusion_ros PRIVATE ${RF_WARNINGS})

add_library(reliability_fusion_camera_ros src/ros/camera_scorer_ros.cpp src/ros/image_conversion.cpp)
add_dependencies(reliability_fusion_camera_ros ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(reliability_fusion_camera_ros reliability_fusion_camera reliability_fusion_ros
  ${catkin_LIBRARIES})
target_compile_options(reliability_fusion_camera_ros PRIVATE ${RF_WARNINGS})

add_library(reliability_fusion_cloud_ros src/ros/cloud_scorer_ros.cpp src/ros/conversions.cpp)
add_dependencies(reliability_fusion_cloud_ros ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(reliability_fusion_cloud_ros reliability_fusion_cloud reliability_fusion_ros
  ${catkin_LIBRARIES})
target_compile_options(reliability_fusion_cloud_ros PRIVATE ${RF_WARNINGS})

add_library(reliability_fusion_laser_ros src/ros/laser_scorer_ros.cpp)
add_dependencies(reliability_fusion_laser_ros ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(reliability_fusion_laser_ros reliability_fusion_laser reliability_fusion_ros ${catkin_LIBRARIES})
target_compile_options(reliability_fusion_laser_ros PRIVATE ${RF_WARNINGS})

add_library(reliability_fusion_nodelets src/nodelets/fusion_nodelet.cpp src/nodelets/camera_scorer_nodelet.cpp
  src/nodelets/cloud_scorer_nodelet.cpp src/nodelets/laser_scorer_nodelet.cpp
  src/nodelets/reliability_markers_nodelet.cpp src/nodelets/score_simulator_nodelet.cpp)
target_link_libraries(reliability_fusion_nodelets reliability_fusion_ros reliability_fusion_camera_ros
  reliability_fusion_cloud_ros reliability_fusion_laser_ros reliability_fusion_simulation ${catkin_LIBRARIES})
target_compile_options(reliability_fusion_nodelets PRIVATE ${RF_WARNINGS})

foreach(n fusion camera_scorer cloud_scorer laser_scorer)
  add_executable(${n}_node src/nodes/${n}_node.cpp)
  target_compile_options(${n}_node PRIVATE ${RF_WARNINGS})
endforeach()
target_link_libraries(fusion_node reliability_fusion_ros ${catkin_LIBRARIES})
target_link_libraries(camera_scorer_node reliability_fusion_camera_ros ${catkin_LIBRARIES})
target_link_libraries(cloud_scorer_node reliability_fusion_cloud_ros ${catkin_LIBRARIES})
target_link_libraries(laser_scorer_node reliability_fusion_laser_ros ${catkin_LIBRARIES})
add_executable(pipeline_manager src/nodes/pipeline_manager_node.cpp)
target_link_libraries(pipeline_manager reliability_fusion_ros ${catkin_LIBRARIES})
target_compile_options(pipeline_manager PRIVATE ${RF_WARNINGS})

# ---- Offline tools (no master) ------------------------------------------------------------------
add_executable(replay src/tools/replay_main.cpp)
target_link_libraries(replay reliability_fusion_io)
add_executable(evaluate src/tools/evaluate_main.cpp)
target_link_libraries(evaluate reliability_fusion_evaluation)
add_executable(score_video src/tools/score_video_main.cpp)
target_link_libraries(score_video reliability_fusion_camera)
add_executable(score_clouds src/tools/score_clouds_main.cpp)
target_include_directories(score_clouds SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(score_clouds reliability_fusion_cloud reliability_fusion_cloud_ros ${PCL_LIBRARIES}
  ${catkin_LIBRARIES})
add_executable(score_scans src/tools/score_scans_main.cpp)
target_link_libraries(score_scans reliability_fusion_laser_ros ${catkin_LIBRARIES})
add_executable(make_demo_bag src/tools/make_demo_bag_main.cpp)
target_link_libraries(make_demo_bag reliability_fusion_cloud_ros reliability_fusion_laser reliability_fusion_io ${catkin_LIBRARIES}
  ${OpenCV_LIBS})
foreach(t replay evaluate score_video score_clouds score_scans make_demo_bag)
  target_compile_options(${t} PRIVATE ${RF_WARNINGS})
  add_dependencies(${t} ${PROJECT_NAME}_generate_messages_cpp)
endforeach()

# ---- Benchmarks (built, not run by the tests: scripts/bench runs them) --------------------------
add_executable(fusion_benchmark bench/fusion_benchmark.cpp)
target_include_directories(fusion_benchmark PRIVATE test/unit/fusion)
target_link_libraries(fusion_benchmark reliability_fusion_core)
add_executable(cloud_benchmark bench/cloud_benchmark.cpp)
target_link_libraries(cloud_benchmark reliability_fusion_cloud)
add_executable(camera_benchmark bench/camera_benchmark.cpp)
target_link_libraries(camera_benchmark reliability_fusion_camera)
add_executable(laser_benchmark bench/laser_benchmark.cpp)
target_link_libraries(laser_benchmark reliability_fusion_laser)
foreach(t fusion_benchmark cloud_benchmark camera_benchmark laser_benchmark)
  target_compile_options(${t} PRIVATE ${RF_WARNINGS})
endforeach()

# ---- Install ------------------------------------------------------------------------------------
install(TARGETS reliability_fusion_core reliability_fusion_io reliability_fusion_simulation
  reliability_fusion_evaluation reliability_fusion_visualization reliability_fusion_camera reliability_fusion_cloud
  reliability_fusion_laser reliability_fusion_ros reliability_fusion_camera_ros reliability_fusion_cloud_ros
  reliability_fusion_laser_ros reliability_fusion_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS replay score_video score_clouds score_scans make_demo_bag evaluate fusion_node camera_scorer_node
  cloud_scorer_node laser_scorer_node pipeline_manager RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/record_fused.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config rviz data DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# the models scripts/install-deps fetched into the workspace (not in git), when they are there
install(DIRECTORY ${RF_MODEL_DIR}/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/models OPTIONAL)

# ---- Tests: tier 1 core gtests (test/unit/<module>/, one file per class), tier 2 rostests ----------
if(CATKIN_ENABLE_TESTING)
  include(cmake/tests.cmake)
endif()
