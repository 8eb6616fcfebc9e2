# tofmpi_widgets: the Qt6 widgets of tofmpi-studio (depth view, VTK cloud view, main window).
# VTK is hosted in our own QOpenGLWidget (vtk_view_widget): Debian's VTK Qt module is Qt5-only.
add_library(tofmpi_widgets STATIC
  vtk_view_widget.h
  vtk_view_widget.cpp
  color_maps.h
  color_maps.cpp
  depth_view.h
  depth_view.cpp
  axis_arrow.h
  axis_arrow.cpp
  cloud_view.h
  cloud_view.cpp
  plane_patch.cpp
  camera_dialog.h
  camera_dialog.cpp
  gt_worker.h
  gt_worker.cpp
  background_scan.cpp
  background_scan.h
  quality_scanner.cpp
  model_scanner.cpp
  model_scanner.h
  quality_scanner.h
  model_runner.h
  model_runner.cpp
  model_bar.h
  model_bar.cpp
  train_job.h
  train_job.cpp
  train_dialog.h
  train_dialog.cpp
  histogram_dialog.h
  histogram_dialog.cpp
  view_panels.h
  view_panels.cpp
  flow_layout.h
  flow_layout.cpp
  parameter_panel.h
  parameter_panel.cpp
  frame_browser.h
  frame_browser.cpp
  overview_chart.h
  overview_chart.cpp
  filmstrip.h
  filmstrip.cpp
  review_commands.h
  review_commands.cpp
  main_window.h
  main_window.cpp
  main_window_menus.cpp
  main_window_triage.cpp
  main_window_review.cpp
  main_window_train.cpp
  about_dialog.h
  about_dialog.cpp
  translations.h
  translations.cpp)
set_target_properties(tofmpi_widgets PROPERTIES AUTOMOC ON)
# Application icon and other resources from resources/, compiled in as :/tofmpi/...
qt_add_resources(tofmpi_widgets tofmpi_resources
  PREFIX /tofmpi
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/tofmpi.svg)
# The licence text for Help > About (:/tofmpi/LICENSE).
qt_add_resources(tofmpi_widgets tofmpi_licence
  PREFIX /tofmpi
  BASE ${PROJECT_SOURCE_DIR}
  FILES ${PROJECT_SOURCE_DIR}/LICENSE)
target_include_directories(tofmpi_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(NOT TOFMPI_WITH_MODEL)
  message(FATAL_ERROR "tofmpi-studio needs the correction model: configure with TOFMPI_WITH_MODEL=ON")
endif()
target_link_libraries(tofmpi_widgets PUBLIC
  tofmpi_core
  tofmpi_model
  Qt6::Widgets
  Qt6::OpenGLWidgets
  Qt6::Charts
  Qt6::Svg
  Qt6::OpenGL
  ${VTK_LIBRARIES})
# Executables linking this library call vtk_module_autoinit themselves; the library needs it
# too so that its own object factories (mappers, render windows) are registered.
vtk_module_autoinit(TARGETS tofmpi_widgets MODULES ${VTK_LIBRARIES})

# Translations (translations/tofmpi_<lang>.ts, edited with Qt Linguist): compiled with lrelease
# and embedded as :/i18n/tofmpi_<lang>.qm. `cmake --build build --target update_translations`
# runs lupdate over the studio's sources to add new texts to the .ts files.
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)
file(GLOB tofmpi_widget_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set(TOFMPI_TS_FILES ${PROJECT_SOURCE_DIR}/translations/tofmpi_de.ts ${PROJECT_SOURCE_DIR}/translations/tofmpi_ro.ts)
set(TOFMPI_TS_SOURCES ${tofmpi_widget_sources} ${PROJECT_SOURCE_DIR}/app/studio/main.cpp)
qt_add_translations(tofmpi_widgets
  TS_FILES ${TOFMPI_TS_FILES}
  SOURCES ${TOFMPI_TS_SOURCES}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)
set(TOFMPI_TS_FILES ${TOFMPI_TS_FILES} PARENT_SCOPE)
set(TOFMPI_TS_SOURCES ${TOFMPI_TS_SOURCES} PARENT_SCOPE)
