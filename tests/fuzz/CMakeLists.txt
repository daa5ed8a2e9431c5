# libFuzzer targets, built with clang by the host build (ExternalProject) or on their own.
cmake_minimum_required(VERSION 3.25)
project(skinwbc_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(SKINWBC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
foreach(t fuzz_can_dispatch fuzz_skin_assembler fuzz_ft_assembler)
  add_executable(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE ${SKINWBC_ROOT}/common/include)
  target_compile_options(${t} PRIVATE ${flags})
  target_link_options(${t} PRIVATE ${flags})
endforeach()

find_package(yaml-cpp REQUIRED)
add_executable(fuzz_config fuzz_config.cpp ${SKINWBC_ROOT}/host/rt/src/config.cpp ${SKINWBC_ROOT}/host/rt/src/config_control.cpp
               ${SKINWBC_ROOT}/host/rt/src/task_reference.cpp)
target_include_directories(fuzz_config PRIVATE ${SKINWBC_ROOT}/host/rt/include ${SKINWBC_ROOT}/common/include)
target_compile_options(fuzz_config PRIVATE ${flags})
target_link_options(fuzz_config PRIVATE ${flags})
target_link_libraries(fuzz_config PRIVATE yaml-cpp)

# The skin's text formats and the URDF loader: our model and estimation sources, with urdfdom.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
set(model_src ${SKINWBC_ROOT}/host/model/src/model.cpp ${SKINWBC_ROOT}/host/model/src/algorithms.cpp ${SKINWBC_ROOT}/host/model/src/sin_cos.cpp
              ${SKINWBC_ROOT}/host/model/src/urdf.cpp)
add_executable(fuzz_skin_files fuzz_skin_files.cpp ${model_src} ${SKINWBC_ROOT}/host/estimation/src/poke_dataset.cpp
               ${SKINWBC_ROOT}/host/estimation/src/skin_geometry.cpp)
add_executable(fuzz_urdf fuzz_urdf.cpp ${model_src})
foreach(t fuzz_skin_files fuzz_urdf)
  target_include_directories(${t} PRIVATE ${SKINWBC_ROOT}/host/model/include ${SKINWBC_ROOT}/host/estimation/include ${SKINWBC_ROOT}/common/include
                                      ${urdfdom_INCLUDE_DIRS})
  target_compile_options(${t} PRIVATE ${flags})
  target_link_options(${t} PRIVATE ${flags})
  target_link_libraries(${t} PRIVATE Eigen3::Eigen ${urdfdom_LIBRARIES} tinyxml)
endforeach()

# Scenario files (yaml-cpp) and firmware images / Intel HEX (header-only io).
add_executable(fuzz_scenario fuzz_scenario.cpp ${SKINWBC_ROOT}/host/sim/src/scenario_file.cpp ${SKINWBC_ROOT}/host/sim/src/experiment_specs.cpp)
target_include_directories(fuzz_scenario PRIVATE ${SKINWBC_ROOT}/host/sim/include ${SKINWBC_ROOT}/host/rt/include ${SKINWBC_ROOT}/common/include)
target_link_libraries(fuzz_scenario PRIVATE yaml-cpp)
add_executable(fuzz_image fuzz_image.cpp)
target_include_directories(fuzz_image PRIVATE ${SKINWBC_ROOT}/host/io/include ${SKINWBC_ROOT}/common/include)
foreach(t fuzz_scenario fuzz_image)
  target_compile_options(${t} PRIVATE ${flags})
  target_link_options(${t} PRIVATE ${flags})
endforeach()
