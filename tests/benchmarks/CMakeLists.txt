find_package(benchmark REQUIRED)
add_executable(bench_io bench_io.cpp)
target_link_libraries(bench_io PRIVATE tofmpi_core benchmark::benchmark)
add_executable(bench_groundtruth bench_groundtruth.cpp ${PROJECT_SOURCE_DIR}/tests/support/scene.cpp)
target_include_directories(bench_groundtruth PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_groundtruth PRIVATE tofmpi_core benchmark::benchmark)
if(TOFMPI_WITH_MODEL)
  add_executable(bench_model bench_model.cpp)
  target_link_libraries(bench_model PRIVATE tofmpi_model benchmark::benchmark)
  target_compile_definitions(bench_model PRIVATE TOFMPI_PYTHON="${TOFMPI_PYTHON}"
    TOFMPI_FPN_SCRIPT="${PROJECT_SOURCE_DIR}/app/tools/tofmpi-fpn.py")
endif()
add_executable(bench_batch bench_batch.cpp)
target_link_libraries(bench_batch PRIVATE Qt6::Core benchmark::benchmark)
target_compile_definitions(bench_batch PRIVATE TOFMPI_CLI="$<TARGET_FILE:tofmpi>")
add_dependencies(bench_batch tofmpi)
add_executable(bench_readers bench_readers.cpp ${PROJECT_SOURCE_DIR}/tests/support/ros1_bag_writer.cpp
               ${PROJECT_SOURCE_DIR}/tests/support/ros2_db3_writer.cpp)
target_include_directories(bench_readers PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(bench_readers SYSTEM PRIVATE ${TOFMPI_ROSBAG_INCLUDE_DIRS})
target_link_libraries(bench_readers PRIVATE tofmpi_core benchmark::benchmark ${TOFMPI_LIB_rosbag_storage}
                      ${TOFMPI_LIB_rostime} ${TOFMPI_LIB_cpp_common} ${TOFMPI_LIB_roscpp_serialization}
                      ${TOFMPI_LIB_console_bridge} ${TOFMPI_LIB_sqlite3} ${TOFMPI_LIB_zstd})
