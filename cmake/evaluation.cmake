# The evaluation of issue 7: the `evaluate` tool (the thesis' experiment on the ROS-free core) and its
# gtest. Included from CMakeLists.txt after the reliability_fusion_core library, whose sources must
# list src/core/evaluation.cpp.
add_executable(evaluate src/tools/evaluate_main.cpp)
target_link_libraries(evaluate reliability_fusion_core)
target_compile_options(evaluate PRIVATE ${RF_WARNINGS})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_evaluation test/test_evaluation.cpp)
  target_link_libraries(test_evaluation reliability_fusion_core gtest_main)
  target_compile_options(test_evaluation PRIVATE ${RF_WARNINGS})
endif()
