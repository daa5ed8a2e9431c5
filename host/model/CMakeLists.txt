find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
add_library(skinwbc_model STATIC src/model.cpp src/algorithms.cpp src/sin_cos.cpp src/urdf.cpp)
set_target_properties(skinwbc_model PROPERTIES EXPORT_NAME model POSITION_INDEPENDENT_CODE ON)
target_include_directories(skinwbc_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skinwbc_model PUBLIC Eigen3::Eigen skinwbc_host_arch PRIVATE ${urdfdom_LIBRARIES} tinyxml)  # tinyxml: the <sensor> elements urdfdom does not read
target_include_directories(skinwbc_model PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_options(skinwbc_model PRIVATE -Wall -Wextra)
install(TARGETS skinwbc_model EXPORT skinwbcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/skinwbc/robots FILES_MATCHING PATTERN "*.urdf" PATTERN "*.stance.yaml" PATTERN "LICENSE" PATTERN "README.md" PATTERN "*.txt" PATTERN "*.ini")  # icub/: its licences and provenance beside the files
