# libFuzzer targets (clang, with address and undefined-behaviour sanitizers): configure a build
# folder of its own with CC=clang CXX=clang++ -DTOFMPI_FUZZ=ON (packaging/setup.sh test does),
# then tests/fuzz/run_fuzzers.sh BUILD SECONDS runs each target on its seed corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TOFMPI_FUZZ needs clang (CC=clang CXX=clang++): libFuzzer is part of it")
endif()

function(tofmpi_fuzz name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE tofmpi_core)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set(TOFMPI_FUZZ_TARGETS ${TOFMPI_FUZZ_TARGETS} fuzz_${name} PARENT_SCOPE)
endfunction()

foreach(reader adi_bin adcam ros_bin fsf ros1_bag ros2_bag mcap aditof raw interleaved png pcd detect)
  tofmpi_fuzz(${reader} fuzz_recording.cpp)
  target_compile_definitions(fuzz_${reader} PRIVATE FUZZ_READER="${reader}")
endforeach()
tofmpi_fuzz(project fuzz_project.cpp)
tofmpi_fuzz(model_metadata fuzz_model_metadata.cpp)
tofmpi_fuzz(params fuzz_params.cpp)
tofmpi_fuzz(manifest fuzz_manifest.cpp)

add_executable(make_fuzz_seeds make_fuzz_seeds.cpp ${PROJECT_SOURCE_DIR}/tests/support/ros1_bag_writer.cpp
               ${PROJECT_SOURCE_DIR}/tests/support/ros2_db3_writer.cpp)
target_include_directories(make_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(make_fuzz_seeds SYSTEM PRIVATE ${TOFMPI_ROSBAG_INCLUDE_DIRS})
target_link_libraries(make_fuzz_seeds PRIVATE tofmpi_core ${TOFMPI_LIB_sqlite3} ${TOFMPI_LIB_zstd} ${TOFMPI_LIB_rosbag_storage} ${TOFMPI_LIB_rostime}
                      ${TOFMPI_LIB_cpp_common} ${TOFMPI_LIB_roscpp_serialization} ${TOFMPI_LIB_console_bridge})
add_custom_target(fuzzers ALL DEPENDS ${TOFMPI_FUZZ_TARGETS} make_fuzz_seeds)
