# Every dependency is a Debian 12 package; scripts/install-deps installs them.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs dnn calib3d)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)  # libpng directly: io/png.cc says why
find_package(octomap REQUIRED)
find_package(Threads REQUIRED)
if(SEMNAV_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(SEMNAV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_library(semnav_octomap INTERFACE)
target_include_directories(semnav_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(semnav_octomap INTERFACE ${OCTOMAP_LIBRARIES})

add_library(semnav_opencv INTERFACE)
target_include_directories(semnav_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(semnav_opencv INTERFACE ${OpenCV_LIBS})

set(SEMNAV_DEPENDENCIES
  Eigen3::Eigen semnav_opencv yaml-cpp nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog
  ZLIB::ZLIB PNG::PNG semnav_octomap Threads::Threads)
