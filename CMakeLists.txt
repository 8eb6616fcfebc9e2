cmake_minimum_required(VERSION 3.25)
# C is required: VTK's package config runs find_package(MPI COMPONENTS C).
project(tofmpi VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Ground truth for ToF multipath planar correction")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TOFMPI_BUILD_GUI "Build tofmpi-studio and the widgets library (needs VTK and Qt6 Widgets)" ON)
option(TOFMPI_BUILD_TESTS "Build the Qt Test suite" ON)
option(TOFMPI_BUILD_BENCHMARKS "Build Google Benchmark programs" ON)
option(TOFMPI_WITH_MODEL "Build the FPN correction model (libtorch)" ON)
option(TOFMPI_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOFMPI_FUZZ "Build the libFuzzer targets (clang; sanitizers on; nothing else by default)" OFF)
if(TOFMPI_FUZZ)
  set(TOFMPI_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(TOFMPI_SANITIZE)
  # Every finding stops the program: UBSan does not recover, ASan aborts.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # Eigen switches to its own aligned allocator under ASan; PCL's (uninstrumented) libraries use
  # malloc's 16-byte alignment, and Eigen objects cross between them: keep one allocator.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()

# libtorch headers use the identifier 'slots'; use Q_SLOTS / Q_SIGNALS / Q_EMIT everywhere.
add_compile_definitions(QT_NO_KEYWORDS)
add_compile_options(-Wall -Wextra)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(PNG REQUIRED)   # 16-bit PNG encoding with fixed filter settings (core/io/png_encode)
find_package(ZLIB REQUIRED)
if(TOFMPI_WITH_MODEL)
  find_package(Torch REQUIRED) # Debian's libtorch-dev (CPU)
endif()

# PCL before VTK: find_package(PCL) overwrites VTK_LIBRARIES with its own (Qt5) list.
find_package(PCL 1.12 REQUIRED COMPONENTS common sample_consensus)

if(TOFMPI_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets Charts Svg)
  # Name the VTK modules we use; never GUISupportQt (Debian builds it against Qt5).
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel RenderingCore RenderingOpenGL2
    InteractionStyle RenderingFreeType RenderingAnnotation FiltersSources)
endif()

set(TOFMPI_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(core/common/version.h.in ${TOFMPI_GENERATED_DIR}/tofmpi/version.h @ONLY)

add_subdirectory(core)
if(TOFMPI_BUILD_GUI)
  add_subdirectory(widgets)
endif()
if(NOT TOFMPI_FUZZ)
  add_subdirectory(app)
endif()

# Desktop files, man pages and the Debian package (not for the sanitizer and fuzzing builds,
# whose programs are not for installing).
if(NOT TOFMPI_SANITIZE)
  add_subdirectory(packaging)
endif()

if(TOFMPI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOFMPI_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
