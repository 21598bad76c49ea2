cmake_minimum_required(VERSION 3.10)
project(bala)

# C++17; warnings are errors on bala's own code (ROS and OpenCV headers are SYSTEM).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(BALA_WARNINGS -Wall -Wextra -Werror)

# Everything ROS runs on Debian's /usr/bin/python3; a pyenv python3 first on PATH has no ROS
# modules. catkin takes PYTHON_EXECUTABLE (pass -DPYTHON_EXECUTABLE=/usr/bin/python3); the
# ament helpers that Debian's pluginlib pulls in look for Python3_EXECUTABLE.
if(NOT PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE /usr/bin/python3)
endif()
# (FindPython3 reads this exact cache name, so it cannot carry the project prefix.)
#catkin_lint: ignore_once global_var_collision
set(Python3_EXECUTABLE ${PYTHON_EXECUTABLE} CACHE FILEPATH "Python used by CMake's FindPython3 (ament helpers)")

find_package(catkin REQUIRED COMPONENTS
  dynamic_reconfigure
  image_transport
  message_generation
  nodelet
  pluginlib
  roscpp
  sensor_msgs
  std_msgs
  std_srvs
)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

catkin_python_setup()

add_message_files(FILES
  FeatureVector.msg
  FrameCaptureStats.msg
  Interaction.msg
  SceneBelief.msg
  SceneWords.msg
  StandinScene.msg
  WordCandidates.msg
)
add_service_files(FILES
  AskHuman.srv
  Associate.srv
  Demonstrate.srv
  Forget.srv
  Label.srv
  LearnScene.srv
  ListScenes.srv
  Reset.srv
  SetScene.srv
)
generate_messages(DEPENDENCIES sensor_msgs std_msgs)
generate_dynamic_reconfigure_options(cfg/FrameCapture.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_frame_capture_core
  CATKIN_DEPENDS dynamic_reconfigure image_transport message_runtime nodelet pluginlib roscpp sensor_msgs std_msgs std_srvs
  DEPENDS OpenCV
)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ---------------------------------------------------------------- frame_capture
# ROS-free core: cadence, validation, conversion, crop and resize.
add_library(${PROJECT_NAME}_frame_capture_core
  src/frame_capture/frame_cadence.cpp
  src/frame_capture/frame_capture_core.cpp
  src/frame_capture/frame_normalizer.cpp
)
target_compile_options(${PROJECT_NAME}_frame_capture_core PRIVATE ${BALA_WARNINGS})
target_link_libraries(${PROJECT_NAME}_frame_capture_core ${OpenCV_LIBRARIES})

# Thin ROS wrapper, as a nodelet (bala/FrameCapture) and a standalone node.
add_library(${PROJECT_NAME}_frame_capture_nodelet src/frame_capture/frame_capture_nodelet.cpp)
target_compile_options(${PROJECT_NAME}_frame_capture_nodelet PRIVATE ${BALA_WARNINGS})
target_link_libraries(${PROJECT_NAME}_frame_capture_nodelet ${PROJECT_NAME}_frame_capture_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_frame_capture_nodelet ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)

add_executable(frame_capture src/frame_capture/frame_capture_node.cpp)
target_compile_options(frame_capture PRIVATE ${BALA_WARNINGS})
target_link_libraries(frame_capture ${catkin_LIBRARIES})

# Benchmark of the per-frame cost (not a test; run by `make bench`).
add_executable(bench_frame_capture test/bench/bench_frame_capture.cpp)
target_compile_options(bench_frame_capture PRIVATE ${BALA_WARNINGS})
target_link_libraries(bench_frame_capture ${PROJECT_NAME}_frame_capture_core)

# ---------------------------------------------------------------- knowledge_node (Python)
# bala.knowledge (ROS-free) + bala.knowledge_node (rospy); scripts are thin entry points.
catkin_install_python(PROGRAMS
  scripts/build_knowledge_graph
  scripts/knowledge_node
  test/bench/bench_knowledge_graph.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

# ---------------------------------------------------------------- teachers and demo (rospy)
catkin_install_python(PROGRAMS
  scripts/baxter_face
  scripts/console_teacher
  scripts/demo_director
  scripts/replay_teacher
  scripts/simulated_cooperator
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

# ---------------------------------------------------------------- perception (rospy + torch)
# cnn_node and lstm_node, pretraining, importers and the perception benchmark.
catkin_install_python(PROGRAMS
  scripts/bench_perception
  scripts/cnn_node
  scripts/import_alexnet
  scripts/import_msvd
  scripts/lstm_node
  scripts/pretrain
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
# The shipped model set (written by `make pretrain`; models/README.md describes it).
install(DIRECTORY models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---------------------------------------------------------------- install
install(TARGETS ${PROJECT_NAME}_frame_capture_core ${PROJECT_NAME}_frame_capture_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS bench_frame_capture frame_capture
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch_xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---------------------------------------------------------------- tests
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)

  catkin_add_gtest(test_frame_capture_core test/gtest/test_frame_capture_core.cpp)
  target_compile_options(test_frame_capture_core PRIVATE ${BALA_WARNINGS})
  target_link_libraries(test_frame_capture_core ${PROJECT_NAME}_frame_capture_core)

  add_rostest(test/rostest/frame_capture.test DEPENDENCIES frame_capture ${PROJECT_NAME}_frame_capture_nodelet
    ${PROJECT_NAME}_generate_messages_py ${PROJECT_NAME}_gencfg)

  add_rostest(test/rostest/knowledge_node.test DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/rostest/teachers.test DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)

  add_rostest(test/rostest/perception.test DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)

  # pytest under Debian's /usr/bin/python3, with results in catkin's test_results folder.
  function(add_pytest_suite name path)
    catkin_run_tests_target("pytest" ${name} "pytest-${name}.xml"
      COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/${path} --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${name}.xml"
      DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)
  endfunction()
  add_pytest_suite(python test/pytest)
endif()
