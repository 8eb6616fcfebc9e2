# tofmpi_core: all logic. Qt6::Core at most (JSON, files), Eigen, PCL (common,
# sample_consensus), OpenCV. Never Qt Gui/Widgets or VTK: tests/test_layering checks it.
add_library(tofmpi_core STATIC
  common/error.cpp
  common/files.cpp
  common/frame_range.cpp
  common/memory.cpp
  geometry/camera.cpp
  geometry/presets.cpp
  geometry/cloud.cpp
  geometry/estimate.cpp
  geometry/sidecar.cpp
  io/frame.cpp
  io/reader_table.cpp
  io/recording.cpp
  io/adi_bin.cpp
  io/adi_bin_writer.cpp
  io/aditof_demo.cpp
  io/raw_plane.cpp
  io/interleaved.cpp
  io/adcam.cpp
  io/adcam_format.cpp
  io/adcam_writer.cpp
  io/ros_bin.cpp
  io/fsf.cpp
  io/ros_messages.cpp
  io/topic_recording.cpp
  io/ros1_bag.cpp
  io/ros2_bag.cpp
  io/mcap.cpp
  io/mcap_writer.cpp
  io/png_folder.cpp
  io/pcd.cpp
  io/cloud_files.cpp
  io/png_encode.cpp
  io/depth_stats.cpp
  io/describe.cpp
  io/export.cpp
  groundtruth/plane.cpp
  groundtruth/ransac.cpp
  groundtruth/params.cpp
  groundtruth/robust.cpp
  groundtruth/pcl_plane.cpp
  groundtruth/floor_axis.cpp
  groundtruth/recording_axis.cpp
  groundtruth/rectify.cpp
  groundtruth/groundtruth.cpp
  groundtruth/physical_scene.cpp
  groundtruth/physical_gt.cpp
  groundtruth/physical_result.cpp
  metrics/curvature.cpp
  metrics/frame_curvature.cpp
  metrics/histogram_plot.cpp
  review/project.cpp
  review/locate.cpp
  review/project_json.cpp
  review/merge.cpp
  review/quality_scan.cpp
  review/model_scan.cpp
  synth/room.cpp
  synth/physical.cpp
  synth/synth.cpp
  batch/batch_run.cpp
  batch/manifest.cpp
  batch/slurm.cpp
  batch/gt_cache.cpp
  batch/accept_rule.cpp
  batch/export_dataset.cpp
  batch/batch_gt.cpp
  model/model_metadata.cpp # torch-free: the model files' metadata
)
target_include_directories(tofmpi_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${TOFMPI_GENERATED_DIR})
target_link_libraries(tofmpi_core PUBLIC
  Qt6::Core
  Eigen3::Eigen
  opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d
  # PCL's common and sample_consensus only: the other PCL targets drag VTK (and Qt5) in.
  ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_COMMON_LIBRARIES}
  PNG::PNG ZLIB::ZLIB)
target_include_directories(tofmpi_core SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
# ROS 1 bags: Debian's librosbag-storage-dev (plain libraries: its CMake files need catkin).
find_path(TOFMPI_ROSBAG_INCLUDE_DIR rosbag/bag.h REQUIRED)
# bag.h includes <pluginlib/class_loader.hpp>, and that the ROS 2 helpers it is built on; Debian
# keeps each in a folder of its own (/usr/include/pluginlib/pluginlib/...).
set(TOFMPI_ROSBAG_INCLUDE_DIRS ${TOFMPI_ROSBAG_INCLUDE_DIR})
foreach(pkg pluginlib class_loader rcpputils rcutils ament_index_cpp)
  find_path(TOFMPI_${pkg}_INCLUDE_DIR ${pkg} PATHS /usr/include/${pkg} NO_DEFAULT_PATH REQUIRED)
  list(APPEND TOFMPI_ROSBAG_INCLUDE_DIRS ${TOFMPI_${pkg}_INCLUDE_DIR})
endforeach()
set(TOFMPI_ROSBAG_INCLUDE_DIRS ${TOFMPI_ROSBAG_INCLUDE_DIRS} CACHE INTERNAL "")
# rosbag2 .db3 (libsqlite3) and MCAP chunks (libzstd, liblz4).
foreach(lib sqlite3 zstd lz4)
  find_library(TOFMPI_LIB_${lib} ${lib} REQUIRED)
  target_link_libraries(tofmpi_core PRIVATE ${TOFMPI_LIB_${lib}})
endforeach()
foreach(lib rosbag_storage rostime cpp_common roscpp_serialization console_bridge)
  find_library(TOFMPI_LIB_${lib} ${lib} REQUIRED)
  target_link_libraries(tofmpi_core PRIVATE ${TOFMPI_LIB_${lib}})
endforeach()
target_include_directories(tofmpi_core SYSTEM PRIVATE ${TOFMPI_ROSBAG_INCLUDE_DIRS})
set_target_properties(tofmpi_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# tofmpi_model: the FPN correction model (libtorch). A library of its own so that programs
# without the model do not load libtorch (which pulls OpenCV's highgui and Qt5 libraries in).
if(TOFMPI_WITH_MODEL)
  add_library(tofmpi_model STATIC
    model/fpn.cpp
    model/loss.cpp
    model/inference.cpp
    model/model_file.cpp
    model/training.cpp
    model/evaluate.cpp
    model/compare.cpp)
  target_link_libraries(tofmpi_model PUBLIC tofmpi_core ${TORCH_LIBRARIES})
  set_target_properties(tofmpi_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
