cmake_minimum_required(VERSION 3.18...3.31)
# C is enabled because PCL's CMake config pulls in VTK, whose MPI target needs it.
project(rvc VERSION 0.1.0 LANGUAGES C CXX)
# PCL's config reads EIGEN_ROOT and calls FindBoost: take the newer behaviour of both.
# (PCLConfig sets its own policy scope, so the defaults are set too.)
foreach(policy CMP0144 CMP0167)
  if(POLICY ${policy})
    cmake_policy(SET ${policy} NEW)
    set(CMAKE_POLICY_DEFAULT_${policy} NEW)
  endif()
endforeach()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(DEFINED SKBUILD)
  set(_rvc_python_default ON)
else()
  set(_rvc_python_default OFF)
endif()
option(RVC_BUILD_PYTHON "Build the pybind11 extension rvc._rvc" ${_rvc_python_default})
option(RVC_BUILD_TESTS "Build the GoogleTest suites and the demo apps" OFF)
option(RVC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(RVC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(RVC_SANITIZED=1)
endif()

# --- dependencies: all four are found up front; each module links only what it needs.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(orocos_kdl REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d aruco)
find_package(PCL REQUIRED COMPONENTS common io sample_consensus segmentation surface)
message(STATUS "rvc: Eigen ${Eigen3_VERSION}, KDL ${orocos_kdl_VERSION}, OpenCV ${OpenCV_VERSION}, PCL ${PCL_VERSION}")

# rvc_add_module(<name> SOURCES ... LINK ...): a static library rvc_<name> (alias rvc::<name>)
# built from cpp/src/<name>, with the public headers of cpp/include.
function(rvc_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_library(rvc_${name} STATIC ${ARG_SOURCES})
  add_library(rvc::${name} ALIAS rvc_${name})
  target_include_directories(rvc_${name} PUBLIC ${PROJECT_SOURCE_DIR}/cpp/include)
  target_link_libraries(rvc_${name} PUBLIC ${ARG_LINK})
  target_compile_options(rvc_${name} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

rvc_add_module(traj
  SOURCES
    cpp/src/traj/piecewise_polynomial.cpp
    cpp/src/traj/evaluate.cpp
    cpp/src/traj/polynomial.cpp
    cpp/src/traj/trapezoidal_profile.cpp
    cpp/src/traj/trapezoidal.cpp
    cpp/src/traj/multipoint_trapezoidal.cpp
    cpp/src/traj/linear_solvers.cpp
    cpp/src/traj/spline_support.cpp
    cpp/src/traj/cubic_spline.cpp
    cpp/src/traj/smoothing_spline.cpp
    cpp/src/traj/path.cpp
    cpp/src/traj/cartesian.cpp
  LINK Eigen3::Eigen)

rvc_add_module(robot
  SOURCES
    cpp/src/robot/ur5.cpp
    cpp/src/robot/ik_analytic.cpp
  LINK Eigen3::Eigen ${orocos_kdl_LIBRARIES})
target_include_directories(rvc_robot PUBLIC ${orocos_kdl_INCLUDE_DIRS})

# PCL headers are included by io.cpp, pcl_fitting.cpp and surface.cpp only; OpenCV by boundary.cpp, regions.cpp,
# features.cpp, calibration.cpp, markers.cpp and stereo.cpp.
rvc_add_module(vision
  SOURCES
    cpp/src/vision/cloud.cpp
    cpp/src/vision/mesh.cpp
    cpp/src/vision/pca.cpp
    cpp/src/vision/fitting.cpp
    cpp/src/vision/pcl_fitting.cpp
    cpp/src/vision/boundary.cpp
    cpp/src/vision/io.cpp
    cpp/src/vision/morphology.cpp
    cpp/src/vision/regions.cpp
    cpp/src/vision/pnp_fiore.cpp
    cpp/src/vision/refine_pose.cpp
    cpp/src/vision/pnp_ransac.cpp
    cpp/src/vision/render.cpp
    cpp/src/vision/features.cpp
    cpp/src/vision/calibration.cpp
    cpp/src/vision/markers.cpp
    cpp/src/vision/stereo.cpp
    cpp/src/vision/surface.cpp
  LINK Eigen3::Eigen opencv_core opencv_imgproc opencv_features2d opencv_calib3d opencv_aruco pcl_common pcl_io pcl_sample_consensus pcl_segmentation pcl_surface pcl_kdtree)
target_include_directories(rvc_vision PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
find_package(Threads REQUIRED)
target_link_libraries(rvc_vision PUBLIC Threads::Threads)

if(RVC_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_rvc MODULE
    cpp/bindings/module.cpp
    cpp/bindings/traj.cpp
    cpp/bindings/robot.cpp
    cpp/bindings/vision.cpp
    cpp/bindings/image.cpp
    cpp/bindings/pose.cpp
    cpp/bindings/camera.cpp
    cpp/bindings/buffer_pool.cpp)
  target_link_libraries(_rvc PRIVATE rvc::traj rvc::robot rvc::vision)
  install(TARGETS _rvc LIBRARY DESTINATION rvc)
endif()

if(RVC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(rvc_traj_tests
    tests/cpp/traj/test_piecewise_polynomial.cpp
    tests/cpp/traj/test_polynomial.cpp
    tests/cpp/traj/test_trapezoidal.cpp
    tests/cpp/traj/test_linear_solvers.cpp
    tests/cpp/traj/test_cubic_spline.cpp
    tests/cpp/traj/test_path.cpp)
  target_link_libraries(rvc_traj_tests PRIVATE rvc::traj GTest::gtest_main)
  gtest_discover_tests(rvc_traj_tests DISCOVERY_MODE PRE_TEST)

  add_executable(rvc_robot_tests tests/cpp/robot/test_ur5.cpp)
  target_link_libraries(rvc_robot_tests PRIVATE rvc::robot GTest::gtest_main)
  gtest_discover_tests(rvc_robot_tests DISCOVERY_MODE PRE_TEST)

  add_executable(rvc_vision_tests tests/cpp/vision/test_vision.cpp tests/cpp/vision/test_image.cpp
    tests/cpp/vision/test_pose.cpp tests/cpp/vision/test_render.cpp)
  target_link_libraries(rvc_vision_tests PRIVATE rvc::vision GTest::gtest_main)
  gtest_discover_tests(rvc_vision_tests DISCOVERY_MODE PRE_TEST)

  # apps/<name>_demo.cpp, run by ctest, passing when its output matches `expect`.
  function(rvc_add_demo name module expect)
    add_executable(rvc_${name}_demo apps/${name}_demo.cpp)
    target_link_libraries(rvc_${name}_demo PRIVATE ${module})
    add_test(NAME apps.${name}_demo COMMAND rvc_${name}_demo)
    set_tests_properties(apps.${name}_demo PROPERTIES PASS_REGULAR_EXPRESSION "${expect}")
  endfunction()

  add_executable(rvc_vision_bench bench/vision_bench.cpp)
  target_link_libraries(rvc_vision_bench PRIVATE rvc::vision pcl_surface pcl_segmentation)
  target_include_directories(rvc_vision_bench PRIVATE ${PCL_INCLUDE_DIRS})

  rvc_add_demo(vision rvc::vision "4 corners")
  rvc_add_demo(image rvc::vision "3 disks, 1 bar")
  rvc_add_demo(pose rvc::vision "poses recovered")
  rvc_add_demo(stereo rvc::vision "stereo depth ok")

  add_executable(rvc_robot_bench bench/robot_bench.cpp)
  target_link_libraries(rvc_robot_bench PRIVATE rvc::robot)

  rvc_add_demo(robot rvc::robot "solutions")
  rvc_add_demo(traj rvc::traj "cartesian: 3 segments")
endif()
