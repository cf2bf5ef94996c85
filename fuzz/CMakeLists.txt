# Fuzz harnesses (libFuzzer) of the package's parsers and conversions, built with clang and
# AddressSanitizer + UndefinedBehaviorSanitizer. A project of its own (not catkin): it compiles the
# sources it needs from ../src directly with the sanitizers, so that the catkin build stays plain.
# scripts/fuzz configures and runs it.
cmake_minimum_required(VERSION 3.10)
project(reliability_fusion_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Eigen3 REQUIRED)

# Eigen sees an allocator that is not sanitized in Debian's libraries: without this flag ASan
# reports a false heap-buffer-overflow in Eigen's aligned free.
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
    -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
add_compile_options(${SANITIZE} -fsanitize=fuzzer-no-link -Wall -Wextra)
add_link_options(-fsanitize=address,undefined)
include_directories(${ROOT}/include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIR})

add_library(rf_fuzz_core STATIC
  ${ROOT}/src/fusion/windowed_statistics.cpp ${ROOT}/src/fusion/inverse_variance_fusion.cpp
  ${ROOT}/src/fusion/estimators.cpp ${ROOT}/src/fusion/fusion_parameters.cpp ${ROOT}/src/fusion/levels.cpp
  ${ROOT}/src/fusion/modality_channel.cpp ${ROOT}/src/fusion/position_fusion.cpp ${ROOT}/src/fusion/fusion_core.cpp
  ${ROOT}/src/io/csv.cpp ${ROOT}/src/io/command_line.cpp ${ROOT}/src/io/replay.cpp)

# rf_fuzzer(NAME SOURCE LIBRARY...)
function(rf_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} rf_fuzz_core)
endfunction()

rf_fuzzer(fuzz_replay_csv fuzz_replay_csv.cpp)
rf_fuzzer(fuzz_fusion_core fuzz_fusion_core.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/ros_harnesses.cmake OPTIONAL)
