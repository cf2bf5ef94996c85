# Harnesses of the readers and message conversions that need PCL or ROS headers (Debian's, in
# /usr/include; ROS messages are header-only, the package's own generated here by gencpp). The
# package's sources are compiled with the sanitizers; Debian's libraries (PCL, roscpp, rosbag) are
# linked as they are: a crash inside them is still caught, their own memory errors are not seen.
# PCL's CMake configuration drags VTK and MPI in: its headers and two libraries are all we need.
find_path(RF_PCL_INCLUDE pcl/io/pcd_io.h PATH_SUFFIXES pcl-1.15 pcl-1.14 pcl-1.13 pcl-1.12 pcl-1.11)
find_program(RF_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(RF_GENCPP /usr/lib/gencpp/gen_cpp.py)
if(NOT RF_PCL_INCLUDE OR NOT EXISTS ${RF_GENCPP} OR NOT EXISTS /usr/include/sensor_msgs/PointCloud2.h)
  message(WARNING "fuzz: PCL, gencpp or sensor_msgs missing: only the ROS-free harnesses are built")
  return()
endif()

# The package's messages (ModalityScore, ModalityState, FusedScore), as catkin generates them.
set(RF_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(RF_MSG_HEADERS)
foreach(m ModalityScore ModalityState FusedScore)
  add_custom_command(OUTPUT ${RF_GEN}/reliability_fusion/${m}.h
    COMMAND ${RF_PYTHON} ${RF_GENCPP} ${ROOT}/msg/${m}.msg -p reliability_fusion -o ${RF_GEN}/reliability_fusion
            -e /usr/share/gencpp -Ireliability_fusion:${ROOT}/msg -Istd_msgs:/usr/share/std_msgs/msg
            -Igeometry_msgs:/usr/share/geometry_msgs/msg > /dev/null
    DEPENDS ${ROOT}/msg/${m}.msg)
  list(APPEND RF_MSG_HEADERS ${RF_GEN}/reliability_fusion/${m}.h)
endforeach()
add_custom_target(rf_fuzz_messages DEPENDS ${RF_MSG_HEADERS})

set(RF_ROS_INCLUDES ${RF_GEN} /usr/include/xmlrpcpp /usr/include/pluginlib /usr/include/class_loader
    /usr/include/ament_index_cpp /usr/include/rcpputils /usr/include/rcutils ${RF_PCL_INCLUDE})
set(RF_ROS_LIBS roscpp rosconsole roscpp_serialization rostime cpp_common xmlrpcpp tf2_ros tf2 console_bridge
    boost_system boost_thread)

# The laser core and its ROS wrapper (planarScanFromMessage, the nodelet's checks).
add_library(rf_fuzz_laser STATIC
  ${ROOT}/src/laser/planar_scan.cpp ${ROOT}/src/laser/scan_segmentation.cpp ${ROOT}/src/laser/segment_features.cpp
  ${ROOT}/src/laser/leg_model.cpp ${ROOT}/src/laser/leg_pairing.cpp ${ROOT}/src/laser/scan_matcher.cpp
  ${ROOT}/src/laser/background_map.cpp ${ROOT}/src/laser/person_tracker.cpp ${ROOT}/src/laser/laser_scorer.cpp
  ${ROOT}/src/ros/laser_scorer_ros.cpp ${ROOT}/src/ros/scorer_ros_common.cpp ${ROOT}/src/ros/parameters.cpp)
target_include_directories(rf_fuzz_laser SYSTEM PUBLIC ${RF_ROS_INCLUDES})
add_dependencies(rf_fuzz_laser rf_fuzz_messages)
target_link_libraries(rf_fuzz_laser rf_fuzz_core)

# The cloud file readers (PCL's PCD reader behind the header check) and the PointCloud2 conversion.
add_library(rf_fuzz_cloud STATIC ${ROOT}/src/cloud/cloud_files.cpp ${ROOT}/src/ros/conversions.cpp
  ${ROOT}/src/ros/fusion_conversions.cpp)
target_include_directories(rf_fuzz_cloud SYSTEM PUBLIC ${RF_ROS_INCLUDES})
add_dependencies(rf_fuzz_cloud rf_fuzz_messages)
target_link_libraries(rf_fuzz_cloud rf_fuzz_core pcl_io pcl_common)

rf_fuzzer(fuzz_pcd_file fuzz_pcd_file.cpp)
target_link_libraries(fuzz_pcd_file rf_fuzz_cloud)
rf_fuzzer(fuzz_cloud_conversion fuzz_cloud_conversion.cpp)
target_link_libraries(fuzz_cloud_conversion rf_fuzz_cloud ${RF_ROS_LIBS})
rf_fuzzer(fuzz_laser_scan fuzz_laser_scan.cpp)
target_link_libraries(fuzz_laser_scan rf_fuzz_laser ${RF_ROS_LIBS})
rf_fuzzer(fuzz_leg_model fuzz_leg_model.cpp)
target_link_libraries(fuzz_leg_model rf_fuzz_laser ${RF_ROS_LIBS})
rf_fuzzer(fuzz_bag_messages fuzz_bag_messages.cpp)
target_link_libraries(fuzz_bag_messages rf_fuzz_cloud rf_fuzz_laser ${RF_ROS_LIBS})
# the bag file check (src/ros/bag_check.cpp) and rosbag behind it
add_library(rf_fuzz_bag STATIC ${ROOT}/src/ros/bag_check.cpp)
rf_fuzzer(fuzz_bag_file fuzz_bag_file.cpp)
target_link_libraries(fuzz_bag_file rf_fuzz_bag rf_fuzz_cloud rf_fuzz_laser rosbag_storage roslz4 bz2 ${RF_ROS_LIBS})
# writes the seeds of these harnesses (by hand: make_seeds test/data/fuzz)
add_executable(make_seeds make_seeds.cpp)
add_dependencies(make_seeds rf_fuzz_messages)
target_link_libraries(make_seeds rosbag_storage roslz4 bz2 ${RF_ROS_LIBS})
foreach(t fuzz_pcd_file fuzz_cloud_conversion fuzz_laser_scan fuzz_leg_model fuzz_bag_messages fuzz_bag_file
          make_seeds)
  target_include_directories(${t} SYSTEM PRIVATE ${RF_ROS_INCLUDES})
endforeach()

# Images: the camera's Image conversion (cv_bridge) and score_video's file reader (OpenCV's decoders).
find_path(RF_OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4)
if(RF_OPENCV_INCLUDE AND EXISTS /usr/include/cv_bridge/cv_bridge.h)
  add_library(rf_fuzz_image STATIC ${ROOT}/src/ros/image_conversion.cpp ${ROOT}/src/camera/image_files.cpp)
  target_include_directories(rf_fuzz_image SYSTEM PUBLIC ${RF_ROS_INCLUDES} ${RF_OPENCV_INCLUDE})
  target_link_libraries(rf_fuzz_image rf_fuzz_core cv_bridge opencv_imgcodecs opencv_imgproc opencv_core ${RF_ROS_LIBS})
  rf_fuzzer(fuzz_image_conversion fuzz_image_conversion.cpp)
  target_link_libraries(fuzz_image_conversion rf_fuzz_image)
  rf_fuzzer(fuzz_image_file fuzz_image_file.cpp)
  target_link_libraries(fuzz_image_file rf_fuzz_image)
else()
  message(WARNING "fuzz: OpenCV or cv_bridge headers missing: the image harnesses are not built")
endif()
