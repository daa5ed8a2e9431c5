# The simulated robot for the scenarios: MuJoCo as the plant (simulation and tests only).
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
add_library(skinwbc_sim STATIC src/mujoco_plant.cpp src/forearm_force.cpp src/floating_scenarios.cpp src/sensors.cpp src/sim_robot.cpp src/plant.cpp
            src/scenario_file.cpp src/scenario_metrics.cpp src/scenario_baseline.cpp src/scenario_run.cpp src/experiment_specs.cpp src/experiment_registry.cpp
            src/simulator.cpp src/experiments.cpp src/floating_experiments.cpp src/stance.cpp)
target_include_directories(skinwbc_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(skinwbc_sim PUBLIC skinwbc_model skinwbc_control skinwbc_estimation skinwbc_common PRIVATE skinwbc_rt mujoco::mujoco yaml-cpp)  # rt: the YAML reader
target_compile_options(skinwbc_sim PRIVATE -Wall -Wextra -Werror -Wno-array-bounds -Wno-stringop-overflow -Wno-restrict)

add_executable(skinwbc-scenario apps/scenario.cpp apps/scenario_score.cpp)
target_link_libraries(skinwbc-scenario PRIVATE skinwbc_sim skinwbc_control skinwbc_model skinwbc_cli)
target_compile_definitions(skinwbc-scenario PRIVATE SKINWBC_BUILD_DIR="${PROJECT_BINARY_DIR}")  # --mode hil: the bench runs a build tree
install(TARGETS skinwbc-scenario)

add_executable(skinwbc-table-5-3 apps/table53.cpp)
target_link_libraries(skinwbc-table-5-3 PRIVATE skinwbc_sim skinwbc_control skinwbc_cli)
install(TARGETS skinwbc-table-5-3)

add_executable(skinwbc-floating-tests apps/floating.cpp)
target_link_libraries(skinwbc-floating-tests PRIVATE skinwbc_sim skinwbc_control skinwbc_cli)
install(TARGETS skinwbc-floating-tests)
