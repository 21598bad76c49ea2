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
  baxter_core_msgs
  dynamic_reconfigure
  geometry_msgs
  image_transport
  message_generation
  nodelet
  pluginlib
  roscpp
  roslib
  sensor_msgs
  std_msgs
  std_srvs
  tf2_ros
)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
find_package(SQLite3 REQUIRED)
# standin: physics, URDF parsing, YAML world files, linear algebra (ROS-free core).
find_package(Bullet REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_python_setup()

add_message_files(FILES
  FeatureVector.msg
  FrameCaptureStats.msg
  Interaction.msg
  QMatrixView.msg
  SceneBelief.msg
  SceneEvent.msg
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
  PressNavigatorButton.srv
  Reset.srv
  SetScene.srv
)
generate_messages(DEPENDENCIES sensor_msgs std_msgs)
generate_dynamic_reconfigure_options(cfg/FrameCapture.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_frame_capture_core ${PROJECT_NAME}_person_core ${PROJECT_NAME}_q_core ${PROJECT_NAME}_standin_core
    ${PROJECT_NAME}_standin_person
  CATKIN_DEPENDS baxter_core_msgs dynamic_reconfigure geometry_msgs image_transport message_runtime nodelet pluginlib roscpp roslib sensor_msgs std_msgs std_srvs tf2_ros
  DEPENDS EIGEN3 OpenCV SQLite3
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

# ---------------------------------------------------------------- viz (rospy)
# bala.viz (ROS-free renderers) + bala.viz_node (rospy): overlay, confidence plot, Q heat map.
catkin_install_python(PROGRAMS scripts/viz_node DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---------------------------------------------------------------- person
# ROS-free core of the stand-in's person: body, IK, gait, scene scripts, captions,
# variations, stream scheduler, and the kinematic reference world.
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS})
add_library(${PROJECT_NAME}_person_core
  src/person/body_model.cpp
  src/person/captions.cpp
  src/person/floor_map.cpp
  src/person/gait.cpp
  src/person/kinematic_world.cpp
  src/person/person_actor.cpp
  src/person/person_model.cpp
  src/person/rng.cpp
  src/person/scene_spec.cpp
  src/person/stream_scheduler.cpp
  src/person/two_link_ik.cpp
  src/person/variations.cpp
  src/person/walk_plan.cpp
)
target_include_directories(${PROJECT_NAME}_person_core SYSTEM PRIVATE ${YAML_CPP_INCLUDE_DIR})
target_compile_options(${PROJECT_NAME}_person_core PRIVATE ${BALA_WARNINGS})
target_link_libraries(${PROJECT_NAME}_person_core ${YAML_CPP_LIBRARIES})

# Command-line tool: scene list, captions (JSON), timelines, checks, silhouette PNGs, streams.
add_executable(person_scenes src/person/silhouette.cpp src/person/tools/person_scenes_main.cpp)
target_compile_options(person_scenes PRIVATE ${BALA_WARNINGS})
target_compile_definitions(person_scenes PRIVATE BALA_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
target_link_libraries(person_scenes ${PROJECT_NAME}_person_core ${OpenCV_LIBRARIES})

# ---------------------------------------------------------------- teachers (rospy)
catkin_install_python(PROGRAMS
  scripts/ablate
  scripts/baxter_face
  scripts/console_teacher
  scripts/demo_director
  scripts/evaluate
  scripts/evaluate_online
  scripts/replay_teacher
  scripts/simulated_cooperator
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

# ---------------------------------------------------------------- q_learner
# ROS-free core: dynamic Q matrix, novelty, asking policy, SQLite persistence.
add_library(${PROJECT_NAME}_q_core
  src/q_learner/answer_plan.cpp
  src/q_learner/asking_policy.cpp
  src/q_learner/episodic_memory.cpp
  src/q_learner/look_drift.cpp
  src/q_learner/memory_match.cpp
  src/q_learner/memory_repair.cpp
  src/q_learner/novelty.cpp
  src/q_learner/q_learner_core.cpp
  src/q_learner/q_matrix.cpp
  src/q_learner/q_matrix_view.cpp
  src/q_learner/q_store.cpp
  src/q_learner/scene_decision.cpp
  src/q_learner/score_average.cpp
  src/q_learner/settings_table.cpp
  src/q_learner/validation.cpp
)
target_compile_options(${PROJECT_NAME}_q_core PRIVATE ${BALA_WARNINGS})
target_include_directories(${PROJECT_NAME}_q_core SYSTEM PRIVATE ${SQLite3_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_q_core ${SQLite3_LIBRARIES})

# Thin ROS wrapper and its ten-line main.
add_executable(q_learner src/q_learner/q_learner_main.cpp src/q_learner/q_learner_node.cpp)
target_compile_options(q_learner PRIVATE ${BALA_WARNINGS})
target_link_libraries(q_learner ${PROJECT_NAME}_q_core ${catkin_LIBRARIES})
add_dependencies(q_learner ${PROJECT_NAME}_generate_messages_cpp)

# Command-line repair of a memory that fails its checks, for a stopped q_learner.
add_executable(repair_memory src/q_learner/repair_memory_main.cpp)
target_compile_options(repair_memory PRIVATE ${BALA_WARNINGS})
target_link_libraries(repair_memory ${PROJECT_NAME}_q_core)

# Python binding (bala._q_core): the offline evaluation runs this very core in-process.
# (Debian's ament helpers already ran FindPython3, so pybind11 takes its FindPython3 path:
# find the development component here, where pybind11 needs python3_add_library.)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 REQUIRED)
add_library(${PROJECT_NAME}_q_core_py MODULE src/q_learner/python_bindings.cpp)
target_compile_options(${PROJECT_NAME}_q_core_py PRIVATE ${BALA_WARNINGS})
target_link_libraries(${PROJECT_NAME}_q_core_py PRIVATE pybind11::module ${PROJECT_NAME}_q_core)
pybind11_extension(${PROJECT_NAME}_q_core_py)
set_target_properties(${PROJECT_NAME}_q_core_py PROPERTIES OUTPUT_NAME _q_core
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})

# Benchmark of a decision + update at the paper's scale (not a test; run by `make bench`).
add_executable(bench_q_learner test/bench/bench_q_learner.cpp)
target_compile_options(bench_q_learner PRIVATE ${BALA_WARNINGS})
target_link_libraries(bench_q_learner ${PROJECT_NAME}_q_core)

# ---------------------------------------------------------------- standin
# The Bullet stand-in for Baxter. ROS-free core: world (Bullet), robot (URDF via urdfdom),
# renderer (bala's rasterizer), Baxter controller, camera rules and the arms' position IK.
# Debian's BulletConfig.cmake gives paths relative to BULLET_ROOT_DIR.
get_filename_component(BALA_BULLET_INCLUDE_DIR "${BULLET_INCLUDE_DIR}" ABSOLUTE BASE_DIR "${BULLET_ROOT_DIR}")
include_directories(SYSTEM ${BALA_BULLET_INCLUDE_DIR} ${EIGEN3_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
add_library(${PROJECT_NAME}_standin_core
  src/standin/baxter_controller.cpp
  src/standin/camera_manager.cpp
  src/standin/digital_io.cpp
  src/standin/endpoint.cpp
  src/standin/mesh.cpp
  src/standin/navigators.cpp
  src/standin/object_catalog.cpp
  src/standin/position_ik.cpp
  src/standin/renderer.cpp
  src/standin/robot_model.cpp
  src/standin/texture.cpp
  src/standin/world.cpp
  src/standin/world_settings.cpp
)
target_compile_definitions(${PROJECT_NAME}_standin_core PUBLIC ${BULLET_DEFINITIONS})
target_compile_options(${PROJECT_NAME}_standin_core PRIVATE ${BALA_WARNINGS})
target_link_libraries(${PROJECT_NAME}_standin_core ${BULLET_LIBRARIES} ${urdfdom_LIBRARIES} ${YAML_CPP_LIBRARIES}
  ${OpenCV_LIBRARIES})

# Thin roscpp node speaking the Baxter SDK interface.
add_executable(baxter_standin src/standin/baxter_standin.cpp src/standin/baxter_standin_node.cpp)
target_compile_options(baxter_standin PRIVATE ${BALA_WARNINGS})
target_link_libraries(baxter_standin ${PROJECT_NAME}_standin_core ${catkin_LIBRARIES})
add_dependencies(baxter_standin ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

# Offline snapshots of the world as PNG (no ROS master), and the renderer/physics benchmark.
add_executable(standin_snapshot src/standin/standin_snapshot.cpp)
target_compile_options(standin_snapshot PRIVATE ${BALA_WARNINGS})
target_link_libraries(standin_snapshot ${PROJECT_NAME}_standin_core ${OpenCV_LIBRARIES})
add_executable(bench_standin test/bench/bench_standin.cpp)
target_compile_options(bench_standin PRIVATE ${BALA_WARNINGS})
target_compile_definitions(bench_standin PRIVATE BALA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(standin_snapshot PRIVATE BALA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_standin ${PROJECT_NAME}_standin_core)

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

# ---------------------------------------------------------------- standin person (scenes)
# The person in the Bullet world: the person library's AnchorProvider / InteractionSink on
# the stand-in World (ROS-free), used by the node and the offline exporter.
add_library(${PROJECT_NAME}_standin_person
  src/standin/clip_renderer.cpp
  src/standin/clip_variation.cpp
  src/standin/person_stream.cpp
  src/standin/person_world.cpp
)
target_compile_options(${PROJECT_NAME}_standin_person PRIVATE ${BALA_WARNINGS})
target_link_libraries(${PROJECT_NAME}_standin_person ${PROJECT_NAME}_standin_core ${PROJECT_NAME}_person_core)
# The live node's person (standin::PersonStream).
target_link_libraries(baxter_standin ${PROJECT_NAME}_standin_person)

# Python binding (bala._standin): the offline exporter renders clips in-process.
add_library(${PROJECT_NAME}_standin_py MODULE src/standin/python_bindings.cpp)
target_compile_options(${PROJECT_NAME}_standin_py PRIVATE ${BALA_WARNINGS})
target_link_libraries(${PROJECT_NAME}_standin_py PRIVATE pybind11::module ${PROJECT_NAME}_standin_person)
pybind11_extension(${PROJECT_NAME}_standin_py)
set_target_properties(${PROJECT_NAME}_standin_py PROPERTIES OUTPUT_NAME _standin
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})
catkin_install_python(PROGRAMS
  scripts/check_separability
  scripts/export_corpus
  test/bench/bench_export.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

# ---------------------------------------------------------------- install
install(TARGETS ${PROJECT_NAME}_q_core_py ${PROJECT_NAME}_standin_py LIBRARY DESTINATION ${CATKIN_PACKAGE_PYTHON_DESTINATION})
install(PROGRAMS tools/env_loader.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}_frame_capture_core ${PROJECT_NAME}_frame_capture_nodelet ${PROJECT_NAME}_person_core ${PROJECT_NAME}_q_core ${PROJECT_NAME}_standin_core
  ${PROJECT_NAME}_standin_person
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS baxter_standin bench_frame_capture bench_q_learner bench_standin frame_capture person_scenes q_learner
  repair_memory standin_snapshot
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch_xml urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---------------------------------------------------------------- tests
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)

  # roslaunch-check on every launch file: referenced packages, nodes, files and args exist.
  roslaunch_add_file_check(launch_xml)

  catkin_add_gtest(test_frame_capture_core test/gtest/test_frame_capture_core.cpp)
  target_compile_options(test_frame_capture_core PRIVATE ${BALA_WARNINGS})
  target_link_libraries(test_frame_capture_core ${PROJECT_NAME}_frame_capture_core)

  foreach(person_test test_person_body test_person_scenes test_person_stream)
    catkin_add_gtest(${person_test} test/gtest/${person_test}.cpp)
    target_compile_options(${person_test} PRIVATE ${BALA_WARNINGS})
    target_compile_definitions(${person_test} PRIVATE BALA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(${person_test} ${PROJECT_NAME}_person_core)
  endforeach()

  add_rostest(test/rostest/frame_capture.test DEPENDENCIES frame_capture ${PROJECT_NAME}_frame_capture_nodelet
    ${PROJECT_NAME}_generate_messages_py ${PROJECT_NAME}_gencfg)

  add_rostest(test/rostest/knowledge_node.test DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/rostest/teachers.test DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)

  # The ROS-free q_learner core, one gtest per module (shared helpers: test/gtest/q_learner_test_helpers.h).
  foreach(q_test answer_plan asking_policy cosine_rule episodic_memory look_drift matrix memory_match memory_repair
          novelty persistence scene_decision score_average session update_rule validation)
    catkin_add_gtest(test_q_${q_test} test/gtest/test_q_${q_test}.cpp)
    target_compile_options(test_q_${q_test} PRIVATE ${BALA_WARNINGS})
    target_include_directories(test_q_${q_test} SYSTEM PRIVATE ${SQLite3_INCLUDE_DIRS})
    target_link_libraries(test_q_${q_test} ${PROJECT_NAME}_q_core ${SQLite3_LIBRARIES})
  endforeach()

  add_rostest(test/rostest/q_learner.test DEPENDENCIES q_learner repair_memory ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/rostest/q_matrix_view.test DEPENDENCIES q_learner ${PROJECT_NAME}_generate_messages_py)
  catkin_add_gtest(test_q_matrix_view test/gtest/test_q_matrix_view.cpp)
  target_compile_options(test_q_matrix_view PRIVATE ${BALA_WARNINGS})
  target_link_libraries(test_q_matrix_view ${PROJECT_NAME}_q_core)

  # standin: core gtests (they read the URDF and world file from the source tree) and rostests.
  foreach(standin_test controller ik io renderer robot_model world)
    catkin_add_gtest(test_standin_${standin_test} test/gtest/test_standin_${standin_test}.cpp)
    target_compile_options(test_standin_${standin_test} PRIVATE ${BALA_WARNINGS})
    target_compile_definitions(test_standin_${standin_test} PRIVATE BALA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(test_standin_${standin_test} ${PROJECT_NAME}_standin_core)
  endforeach()
  add_rostest(test/rostest/standin.test DEPENDENCIES baxter_standin ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/rostest/standin_camera_rate.test DEPENDENCIES baxter_standin)
  add_rostest(test/rostest/standin_ik.test DEPENDENCIES baxter_standin)

  add_rostest(test/rostest/perception.test DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)
  # viz: synthetic inputs -> the three images; rviz loads config/bala.rviz under Xvfb.
  add_rostest(test/rostest/viz.test DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/rostest/rviz_config.test)

  # standin person: the person's scenes in the Bullet world.
  catkin_add_gtest(test_standin_person test/gtest/test_standin_person.cpp)
  target_compile_options(test_standin_person PRIVATE ${BALA_WARNINGS})
  target_compile_definitions(test_standin_person PRIVATE BALA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_standin_person ${PROJECT_NAME}_standin_person)
  # The live node's performance of (scene, seed) vs the exporter's clip of that seed.
  catkin_add_gtest(test_standin_clip_variation test/gtest/test_standin_clip_variation.cpp)
  target_compile_options(test_standin_clip_variation PRIVATE ${BALA_WARNINGS})
  target_compile_definitions(test_standin_clip_variation PRIVATE BALA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_standin_clip_variation ${PROJECT_NAME}_standin_person)
  # The person in the live node: set_scene, skeleton tf, demonstrate (the camera rate with the
  # person is standin_camera_rate.test: the person is on by default).
  add_rostest(test/rostest/standin_set_scene.test DEPENDENCIES baxter_standin ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/rostest/standin_set_scene_performance.test DEPENDENCIES baxter_standin
              ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/rostest/standin_skeleton.test DEPENDENCIES baxter_standin ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/rostest/standin_demonstrate.test DEPENDENCIES baxter_standin ${PROJECT_NAME}_generate_messages_py)

  # pytest under Debian's /usr/bin/python3, with results in catkin's test_results folder.
  function(add_pytest_suite name path)
    catkin_run_tests_target("pytest" ${name} "pytest-${name}.xml"
      COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/${path} --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${name}.xml"
      DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)
  endfunction()
  add_pytest_suite(python test/pytest)
  # test/integration (a shortened live demo on the stand-in with the shipped models, then its bag
  # replayed; about 5 min) runs under `make e2e`, not here: with it make test took 14.5 min on a
  # machine with the packages already installed, over the 15-minute budget once apt has to run.
endif()
