# Qt Test suite, run by CTest. Labels: unit, cli, gui, data (needs ../shared), cluster (Slurm).
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
set(CMAKE_AUTOMOC ON)

# Shared real and ADI data, found relative to the repository (tests skip when it is absent).
set(TOFMPI_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Folder with the shared data")
find_program(XVFB_RUN xvfb-run)

add_library(tofmpi_test_support STATIC support/test_support.cpp support/scene.cpp support/scene_score.cpp support/ros1_bag_writer.cpp
            support/ros2_db3_writer.cpp)
target_include_directories(tofmpi_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tofmpi_test_support PUBLIC Qt6::Test tofmpi_core)
# The ROS 1 bag writer of the fixtures (librosbag-storage, found by core/CMakeLists.txt).
target_include_directories(tofmpi_test_support SYSTEM PRIVATE ${TOFMPI_ROSBAG_INCLUDE_DIRS})
target_link_libraries(tofmpi_test_support PRIVATE ${TOFMPI_LIB_rosbag_storage} ${TOFMPI_LIB_rostime}
                      ${TOFMPI_LIB_cpp_common} ${TOFMPI_LIB_roscpp_serialization} ${TOFMPI_LIB_console_bridge}
                      ${TOFMPI_LIB_sqlite3} ${TOFMPI_LIB_zstd})
target_compile_definitions(tofmpi_test_support PUBLIC
  TOFMPI_SHARED_DIR="${TOFMPI_SHARED_DIR}"
  TOFMPI_BUILD_DIR="${PROJECT_BINARY_DIR}")

# tofmpi_test(NAME SOURCES ... [LIBS ...] [LABELS ...] [GUI])
function(tofmpi_test name)
  cmake_parse_arguments(T "GUI" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE tofmpi_test_support ${T_LIBS})
  target_compile_definitions(${name} PRIVATE TOFMPI_CLI="$<TARGET_FILE:tofmpi>")
  add_dependencies(${name} tofmpi)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if(T_GUI)
    if(NOT XVFB_RUN)
      message(FATAL_ERROR "xvfb-run is needed for the GUI tests (apt-get install xvfb xauth)")
    endif()
    add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24 -nolisten tcp"
             $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  if(TOFMPI_SANITIZE)
    target_compile_definitions(${name} PRIVATE TOFMPI_SANITIZED=1)
  endif()
  # libtorch's OpenMP threads sleep instead of spinning when they wait: CTest runs two tests at
  # once on two cores, and spinning threads of one test took the CPU from the other (two model
  # tests side by side under ASan: 114 s spinning, 63 s passive).
  set(env "XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/xdg-runtime" "OMP_WAIT_POLICY=PASSIVE")
  if(T_GUI AND TOFMPI_SANITIZE)
    # Mesa's llvmpipe (the OpenGL of Xvfb) leaks at exit from a module it has unloaded, which
    # LeakSanitizer cannot name for a suppression: the GUI tests (and the studio they start)
    # run with ASan and UBSan but without leak detection.
    list(APPEND env "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  set_tests_properties(${name} PROPERTIES
    LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "${env}")
endfunction()
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/xdg-runtime)
file(CHMOD ${PROJECT_BINARY_DIR}/xdg-runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

tofmpi_test(test_geometry SOURCES unit/test_geometry.cpp LABELS unit)
tofmpi_test(test_readers SOURCES unit/test_readers.cpp LABELS unit data)
tofmpi_test(test_formats SOURCES unit/test_formats.cpp LABELS unit)
tofmpi_test(test_interleaved SOURCES unit/test_interleaved.cpp LABELS unit data)
tofmpi_test(test_adcam SOURCES unit/test_adcam.cpp LABELS unit)
tofmpi_test(test_ros_bin SOURCES unit/test_ros_bin.cpp LABELS unit)
tofmpi_test(test_fsf SOURCES unit/test_fsf.cpp LABELS unit)
tofmpi_test(test_ros1_bag SOURCES unit/test_ros1_bag.cpp LABELS unit)
tofmpi_test(test_ros2_bag SOURCES unit/test_ros2_bag.cpp LABELS unit)
target_compile_definitions(test_ros1_bag PRIVATE TOFMPI_TEST_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}/support")
tofmpi_test(test_synth SOURCES unit/test_synth.cpp LABELS unit)
tofmpi_test(test_physical_mpi SOURCES unit/test_physical_mpi.cpp LABELS unit)
tofmpi_test(test_physical_gt SOURCES unit/test_physical_gt.cpp LABELS unit)
tofmpi_test(test_plane_real SOURCES unit/test_plane_real.cpp LIBS ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
            LABELS unit data)
target_include_directories(test_plane_real SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
tofmpi_test(test_groundtruth SOURCES unit/test_groundtruth.cpp LABELS unit)
tofmpi_test(test_floor_axis SOURCES unit/test_floor_axis.cpp LABELS unit)
tofmpi_test(test_metrics SOURCES unit/test_metrics.cpp LABELS unit data)
tofmpi_test(test_cli SOURCES cli/test_cli.cpp LABELS cli TIMEOUT 600)
tofmpi_test(test_physical_cli SOURCES cli/test_physical_cli.cpp LABELS cli TIMEOUT 600)
target_compile_definitions(test_cli PRIVATE TOFMPI_CMAKE="${CMAKE_COMMAND}")
tofmpi_test(test_batch SOURCES cli/test_batch.cpp LABELS cli TIMEOUT 600)
tofmpi_test(test_bad_input SOURCES cli/test_bad_input.cpp LABELS cli TIMEOUT 300)
if(TOFMPI_WITH_MODEL)
  target_compile_definitions(test_batch PRIVATE TOFMPI_MODEL_CLI)
  target_compile_definitions(test_bad_input PRIVATE TOFMPI_MODEL_CLI)
  target_compile_definitions(test_physical_cli PRIVATE TOFMPI_MODEL_CLI)
endif()
if(TOFMPI_WITH_MODEL)
  tofmpi_test(test_model SOURCES unit/test_model.cpp LIBS tofmpi_model LABELS unit TIMEOUT 600)
  tofmpi_test(test_model_input SOURCES unit/test_model_input.cpp LIBS tofmpi_model LABELS unit TIMEOUT 600)
  tofmpi_test(test_model_guided SOURCES unit/test_model_guided.cpp LIBS tofmpi_model LABELS unit TIMEOUT 600)
  tofmpi_test(test_train_control SOURCES cli/test_train_control.cpp LABELS cli TIMEOUT 600)
  tofmpi_test(test_model_review_cli SOURCES cli/test_model_review_cli.cpp LIBS tofmpi_model LABELS cli TIMEOUT 600)
  # Debian's python3-torch (the system interpreter: a pyenv python3 would not see it).
  find_program(TOFMPI_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT TOFMPI_PYTHON)
    set(TOFMPI_PYTHON python3)
  endif()
  tofmpi_test(test_model_parity SOURCES unit/test_model_parity.cpp LIBS tofmpi_model LABELS unit TIMEOUT 600)
  target_compile_definitions(test_model_parity PRIVATE TOFMPI_PYTHON="${TOFMPI_PYTHON}"
    TOFMPI_FPN_SCRIPT="${PROJECT_SOURCE_DIR}/app/tools/tofmpi-fpn.py")
endif()
# The cluster jobs of packaging/cluster/ on a one-node Slurm (slurm-wlm, munge) that the test
# starts on 127.0.0.1 and stops again. It skips, exiting with 77, only when the daemons cannot run
# here, and says why; .ci/run sets TOFMPI_REQUIRE_CLUSTER=1, which makes that a failure. Not in
# sanitizer builds: it runs the batch commands under the scheduler, whose code test_batch covers
# there, and its time is the scheduler's.
if(NOT TOFMPI_SANITIZE)
  tofmpi_test(test_cluster SOURCES cluster/test_cluster.cpp cluster/local_slurm.cpp LABELS cluster TIMEOUT 300)
  target_compile_definitions(test_cluster PRIVATE TOFMPI_CLUSTER_SCRIPTS="${PROJECT_SOURCE_DIR}/packaging/cluster")
  set_tests_properties(test_cluster PROPERTIES SKIP_RETURN_CODE 77)
endif()
tofmpi_test(test_review SOURCES unit/test_review.cpp LABELS unit TIMEOUT 60)
tofmpi_test(test_review_merge SOURCES unit/test_review_merge.cpp LABELS unit TIMEOUT 60)
tofmpi_test(test_quality_scan SOURCES unit/test_quality_scan.cpp LABELS unit TIMEOUT 120)
tofmpi_test(test_model_scan SOURCES unit/test_model_scan.cpp LABELS unit TIMEOUT 120)
add_executable(review_kill_writer unit/review_kill_writer.cpp)
target_link_libraries(review_kill_writer PRIVATE tofmpi_core)
tofmpi_test(test_review_kill SOURCES unit/test_review_kill.cpp LABELS unit TIMEOUT 60)
target_compile_definitions(test_review_kill PRIVATE REVIEW_KILL_WRITER="$<TARGET_FILE:review_kill_writer>")
add_dependencies(test_review_kill review_kill_writer)

# Layering: tofmpi_core and tofmpi must not link Qt Gui/Widgets, Qt5 or VTK.
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/layering/tofmpi_core.links
     CONTENT "$<TARGET_PROPERTY:tofmpi_core,LINK_LIBRARIES>\n$<TARGET_PROPERTY:tofmpi_core,INTERFACE_LINK_LIBRARIES>\n")
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/layering/tofmpi.links
     CONTENT "$<TARGET_PROPERTY:tofmpi,LINK_LIBRARIES>\n")
tofmpi_test(test_layering SOURCES unit/test_layering.cpp LABELS unit)
target_compile_definitions(test_layering PRIVATE
  TOFMPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TOFMPI_LINKS_DIR="${PROJECT_BINARY_DIR}/layering")

if(TOFMPI_BUILD_GUI)
  tofmpi_test(test_studio GUI SOURCES gui/test_studio.cpp LIBS tofmpi_widgets LABELS gui)
  vtk_module_autoinit(TARGETS test_studio MODULES ${VTK_LIBRARIES})
  tofmpi_test(test_review_studio GUI SOURCES gui/test_review_studio.cpp LIBS tofmpi_widgets LABELS gui)
  vtk_module_autoinit(TARGETS test_review_studio MODULES ${VTK_LIBRARIES})
  target_compile_definitions(test_review_studio PRIVATE TOFMPI_STUDIO="$<TARGET_FILE:tofmpi-studio>")
  add_dependencies(test_review_studio tofmpi-studio)
  tofmpi_test(test_layout_studio GUI SOURCES gui/test_layout_studio.cpp LIBS tofmpi_widgets LABELS gui)
  vtk_module_autoinit(TARGETS test_layout_studio MODULES ${VTK_LIBRARIES})
  tofmpi_test(test_triage_studio GUI SOURCES gui/test_triage_studio.cpp LIBS tofmpi_widgets LABELS gui)
  vtk_module_autoinit(TARGETS test_triage_studio MODULES ${VTK_LIBRARIES})
  tofmpi_test(test_floor_axis_studio GUI SOURCES gui/test_floor_axis_studio.cpp LIBS tofmpi_widgets LABELS gui)
  vtk_module_autoinit(TARGETS test_floor_axis_studio MODULES ${VTK_LIBRARIES})
  tofmpi_test(test_recordings_studio GUI SOURCES gui/test_recordings_studio.cpp LIBS tofmpi_widgets LABELS gui data)
  vtk_module_autoinit(TARGETS test_recordings_studio MODULES ${VTK_LIBRARIES})
  tofmpi_test(test_train_studio GUI SOURCES gui/test_train_studio.cpp LIBS tofmpi_widgets LABELS gui TIMEOUT 900)
  vtk_module_autoinit(TARGETS test_train_studio MODULES ${VTK_LIBRARIES})
  add_dependencies(test_train_studio tofmpi-model)
  tofmpi_test(test_i18n GUI SOURCES gui/test_i18n.cpp LIBS tofmpi_widgets LABELS gui)
  vtk_module_autoinit(TARGETS test_i18n MODULES ${VTK_LIBRARIES})
  # The files lupdate reads for the catalogues (widgets/CMakeLists.txt), one per line.
  string(REPLACE ";" "\n" ts_sources "${TOFMPI_TS_SOURCES}")
  file(WRITE ${PROJECT_BINARY_DIR}/i18n/ts_sources.txt "${ts_sources}\n")
  target_compile_definitions(test_i18n PRIVATE TOFMPI_STUDIO="$<TARGET_FILE:tofmpi-studio>"
    TOFMPI_LUPDATE="$<TARGET_FILE:Qt6::lupdate>" TOFMPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TOFMPI_TS_SOURCES_FILE="${PROJECT_BINARY_DIR}/i18n/ts_sources.txt")
  add_dependencies(test_i18n tofmpi-studio)
endif()

if(TOFMPI_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# The Debian package of this build (CPack), checked and installed into a scratch root. Not in
# sanitizer builds: the package is made from the release build.
if(TOFMPI_BUILD_GUI AND TOFMPI_WITH_MODEL AND NOT TOFMPI_SANITIZE)
  tofmpi_test(test_package SOURCES packaging/test_package.cpp LABELS packaging TIMEOUT 900)
  target_compile_definitions(test_package PRIVATE TOFMPI_CPACK="${CMAKE_CPACK_COMMAND}"
                             TOFMPI_VERSION_STRING="${PROJECT_VERSION}")
  add_dependencies(test_package tofmpi-studio tofmpi-model manpages debian_changelog)
endif()
