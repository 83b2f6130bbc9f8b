cmake_minimum_required(VERSION 3.18...3.31)
# The version is pyproject.toml's, the single place it is written.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" _rvc_pyproject)
if(NOT _rvc_pyproject MATCHES "\nversion = \"([0-9]+\\.[0-9]+\\.[0-9]+)\"")
  message(FATAL_ERROR "rvc: no version = \"X.Y.Z\" line in pyproject.toml")
endif()
# C is enabled because PCL's CMake config pulls in VTK, whose MPI target needs it.
project(rvc VERSION ${CMAKE_MATCH_1} LANGUAGES C CXX)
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
option(RVC_BUILD_PYTHON "Build the pybind11 extension modules rvc._<domain>" ${_rvc_python_default})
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
find_package(urdfdom REQUIRED)  # URDF parsing; the KDL chain is built from its model
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d aruco)
find_package(PCL REQUIRED COMPONENTS common io sample_consensus segmentation surface)
message(STATUS "rvc: Eigen ${Eigen3_VERSION}, KDL ${orocos_kdl_VERSION}, OpenCV ${OpenCV_VERSION}, PCL ${PCL_VERSION}")

# rvc_add_module(<name> SOURCES ... PUBLIC ... PRIVATE ...): a library rvc_<name> (alias and
# exported name rvc::<name>; static unless BUILD_SHARED_LIBS) built from cpp/src/<name>, with
# the public headers of cpp/include. PUBLIC lists what its public headers need (Eigen alone:
# PCL, OpenCV and KDL stay in the sources), PRIVATE what only its sources use.
include(GNUInstallDirs)
function(rvc_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(rvc_${name} ${ARG_SOURCES})
  add_library(rvc::${name} ALIAS rvc_${name})
  set_target_properties(rvc_${name} PROPERTIES EXPORT_NAME ${name} VERSION ${PROJECT_VERSION}
                                               SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(rvc_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(rvc_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  target_compile_options(rvc_${name} PRIVATE -Wall -Wextra -Wpedantic)
  set_property(GLOBAL APPEND PROPERTY RVC_MODULES rvc_${name})
endfunction()

rvc_add_module(traj
  SOURCES
    cpp/src/traj/piecewise_polynomial.cpp
    cpp/src/traj/evaluate.cpp
    cpp/src/traj/polynomial.cpp
    cpp/src/traj/phases.cpp
    cpp/src/traj/trapezoidal_profile.cpp
    cpp/src/traj/trapezoidal.cpp
    cpp/src/traj/multipoint_trapezoidal.cpp
    cpp/src/traj/double_s_profile.cpp
    cpp/src/traj/double_s.cpp
    cpp/src/traj/multipoint_blend.cpp
    cpp/src/traj/linear_solvers.cpp
    cpp/src/traj/spline_support.cpp
    cpp/src/traj/cubic_spline.cpp
    cpp/src/traj/bspline.cpp
    cpp/src/traj/bspline_collocation.cpp
    cpp/src/traj/orientation_spline.cpp
    cpp/src/traj/smoothing_spline.cpp
    cpp/src/traj/path.cpp
    cpp/src/traj/cartesian.cpp
    cpp/src/traj/time_optimal.cpp
    cpp/src/traj/time_optimal_solve.cpp
    cpp/src/traj/time_optimal_output.cpp
    cpp/src/traj/time_optimal_filter.cpp
    cpp/src/traj/time_optimal_jerk.cpp
  PUBLIC Eigen3::Eigen)

rvc_add_module(robot
  SOURCES
    cpp/src/robot/serial_robot.cpp
    cpp/src/robot/ik_numeric.cpp
    cpp/src/robot/urdf.cpp
    cpp/src/robot/universal_robot.cpp
    cpp/src/robot/universal_robot_ik.cpp
    cpp/src/robot/franka_panda.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE ${orocos_kdl_LIBRARIES} urdfdom::urdfdom_model ${console_bridge_LIBRARIES})
target_include_directories(rvc_robot PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})

# The vision family is three modules: vision (clouds, meshes, PCA, fitting, boundaries, files),
# image (2D morphology and regions) and camera (intrinsics, poses, rendering, features,
# calibration, markers, stereo, surfaces). PCL headers are included by vision/io.cpp,
# vision/pcl_fitting.cpp and camera/surface.cpp only; OpenCV's by vision/boundary.cpp,
# image/regions.cpp and the camera sources that say so.
find_package(Threads REQUIRED)

rvc_add_module(camera
  SOURCES
    cpp/src/camera/pnp_fiore.cpp
    cpp/src/camera/refine_pose.cpp
    cpp/src/camera/pnp_ransac.cpp
    cpp/src/camera/render.cpp
    cpp/src/camera/features.cpp
    cpp/src/camera/calibration.cpp
    cpp/src/camera/markers.cpp
    cpp/src/camera/marker_edges.cpp
    cpp/src/camera/stereo.cpp
    cpp/src/camera/surface.cpp
    cpp/src/camera/distortion.cpp
    cpp/src/camera/fusion.cpp
    cpp/src/camera/vertex_colors.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE Threads::Threads opencv_core opencv_imgproc opencv_features2d opencv_calib3d opencv_aruco pcl_common
          pcl_surface pcl_kdtree)
target_include_directories(rvc_camera PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
# Fiore's per-point loops take square roots of numbers >= 1: without errno they become
# plain (and vectorisable) instructions.
set_source_files_properties(cpp/src/camera/pnp_fiore.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

rvc_add_module(vision
  SOURCES
    cpp/src/vision/cloud.cpp
    cpp/src/vision/mesh.cpp
    cpp/src/vision/pca.cpp
    cpp/src/vision/fitting.cpp
    cpp/src/vision/pcl_fitting.cpp
    cpp/src/vision/boundary.cpp
    cpp/src/vision/io.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE Threads::Threads opencv_core opencv_imgproc pcl_common pcl_io pcl_sample_consensus pcl_segmentation)
target_include_directories(rvc_vision PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

rvc_add_module(image
  SOURCES
    cpp/src/image/morphology.cpp
    cpp/src/image/region_shape.cpp
    cpp/src/image/regions.cpp
  PRIVATE opencv_core opencv_imgproc)
target_include_directories(rvc_image PRIVATE ${OpenCV_INCLUDE_DIRS})

if(RVC_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  # One extension module per domain, rvc._<domain>, from cpp/bindings/<domain>/*.cpp: importing
  # rvc.traj loads neither PCL nor OpenCV.
  add_library(rvc_bindings_common STATIC cpp/bindings/common/buffer_pool.cpp cpp/bindings/common/checked.cpp
                                         cpp/bindings/common/convert.cpp)
  target_link_libraries(rvc_bindings_common PUBLIC Eigen3::Eigen pybind11::headers Python::Module)
  target_include_directories(rvc_bindings_common PUBLIC ${PROJECT_SOURCE_DIR}/cpp/include)
  foreach(domain traj robot vision image camera)
    file(GLOB _sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cpp/bindings/${domain}/*.cpp)
    pybind11_add_module(_${domain} MODULE ${_sources})
    target_link_libraries(_${domain} PRIVATE rvc::${domain} rvc_bindings_common)
    install(TARGETS _${domain} LIBRARY DESTINATION rvc COMPONENT python)
  endforeach()
  # The commit the module was built from (git describe, "-dirty" with uncommitted changes;
  # empty outside a checkout), for the report's first line. Written at every configure,
  # which every pip install of the package runs.
  execute_process(
    COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty --abbrev=12
    OUTPUT_VARIABLE RVC_GIT_COMMIT
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  file(WRITE ${PROJECT_BINARY_DIR}/_build_info.py "commit = \"${RVC_GIT_COMMIT}\"\n")
  install(FILES ${PROJECT_BINARY_DIR}/_build_info.py DESTINATION rvc COMPONENT python)
endif()

if(RVC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # tests/cpp/<module>/test_<name>.cpp, one executable per module.
  foreach(module traj robot vision image camera)
    file(GLOB _tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cpp/${module}/test_*.cpp)
    add_executable(rvc_${module}_tests ${_tests})
    target_link_libraries(rvc_${module}_tests PRIVATE rvc::${module} GTest::gtest_main)
    gtest_discover_tests(rvc_${module}_tests DISCOVERY_MODE PRE_TEST)
  endforeach()
  # The marker tests draw their boards with OpenCV itself.
  target_link_libraries(rvc_camera_tests PRIVATE opencv_aruco opencv_imgproc)
  target_include_directories(rvc_camera_tests PRIVATE ${OpenCV_INCLUDE_DIRS})

  # apps/<name>_demo.cpp, run by ctest, passing when its output matches `expect`.
  function(rvc_add_demo name expect)
    add_executable(rvc_${name}_demo apps/${name}_demo.cpp)
    target_link_libraries(rvc_${name}_demo PRIVATE ${ARGN})
    add_test(NAME apps.${name}_demo COMMAND rvc_${name}_demo)
    set_tests_properties(apps.${name}_demo PROPERTIES PASS_REGULAR_EXPRESSION "${expect}")
  endfunction()

  rvc_add_demo(traj "cartesian: 3 segments" rvc::traj)
  rvc_add_demo(robot "solutions" rvc::robot)
  rvc_add_demo(vision "4 corners" rvc::vision)
  rvc_add_demo(image "3 disks, 1 bar" rvc::image)
  rvc_add_demo(pose "poses recovered" rvc::camera)
  rvc_add_demo(stereo "stereo depth ok" rvc::camera)

  # The benchmarks (make bench), only in optimised builds: a sanitised one never runs them.
  # Not part of the default build: make bench builds them when it runs them.
  if(NOT RVC_SANITIZE)
    add_executable(rvc_vision_bench EXCLUDE_FROM_ALL bench/vision_bench.cpp)
    target_link_libraries(rvc_vision_bench PRIVATE rvc::vision rvc::camera pcl_surface pcl_segmentation)
    target_include_directories(rvc_vision_bench PRIVATE ${PCL_INCLUDE_DIRS})

    add_executable(rvc_traj_bench EXCLUDE_FROM_ALL bench/traj_bench.cpp)
    target_link_libraries(rvc_traj_bench PRIVATE rvc::traj)

    add_executable(rvc_robot_bench EXCLUDE_FROM_ALL bench/robot_bench.cpp)
    target_link_libraries(rvc_robot_bench PRIVATE rvc::robot ${orocos_kdl_LIBRARIES})
    target_include_directories(rvc_robot_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})

    add_executable(rvc_time_optimal_bench EXCLUDE_FROM_ALL bench/time_optimal_bench.cpp)
    target_link_libraries(rvc_time_optimal_bench PRIVATE rvc::traj)
  endif()
endif()

# --- install: headers, libraries and the CMake package (component rvc_dev; the Python wheel
# installs component python only). find_package(rvc [COMPONENTS traj robot ...]) then gives
# the targets rvc::traj, rvc::robot, rvc::image, rvc::camera, rvc::vision.
include(CMakePackageConfigHelpers)
get_property(_rvc_modules GLOBAL PROPERTY RVC_MODULES)
set(RVC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rvc)
install(TARGETS ${_rvc_modules} EXPORT rvcTargets COMPONENT rvc_dev
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY cpp/include/rvc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT rvc_dev)
install(EXPORT rvcTargets NAMESPACE rvc:: DESTINATION ${RVC_INSTALL_CMAKEDIR} COMPONENT rvc_dev)
if(BUILD_SHARED_LIBS)
  set(RVC_SHARED ON)
else()
  set(RVC_SHARED OFF)
endif()
configure_package_config_file(cmake/rvcConfig.cmake.in ${PROJECT_BINARY_DIR}/rvcConfig.cmake
                              INSTALL_DESTINATION ${RVC_INSTALL_CMAKEDIR})
# 0.x: a new minor version may break the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rvcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rvcConfig.cmake ${PROJECT_BINARY_DIR}/rvcConfigVersion.cmake
        DESTINATION ${RVC_INSTALL_CMAKEDIR} COMPONENT rvc_dev)
