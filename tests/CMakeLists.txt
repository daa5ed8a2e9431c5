find_package(GTest REQUIRED)
include(GoogleTest)

# Every ctest test carries a LABELS area (see DEVELOPERS.md).
# A group of tests that cannot be built here is a warning; under CI=true it stops the configuration,
# so that a CI run never passes with tests silently dropped.
function(skinwbc_tests_dropped why)
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "CI=true: ${why}")
  else()
    message(WARNING "${why}")
  endif()
endfunction()
function(skinwbc_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS "${label}" DISCOVERY_TIMEOUT 60)
endfunction()

# --- protocol ---------------------------------------------------------------------------------------
skinwbc_gtest(test_protocol protocol unit/protocol/golden_test.cpp unit/protocol/property_test.cpp
              unit/protocol/malformed_test.cpp unit/protocol/assemble_test.cpp unit/protocol/bus_test.cpp
              unit/protocol/sync_cycle_test.cpp unit/protocol/checklist_test.cpp)
target_link_libraries(test_protocol PRIVATE skinwbc_common)
skinwbc_strict(test_protocol)

skinwbc_gtest(test_dds_loopback protocol unit/protocol/dds_loopback_test.cpp)
target_link_libraries(test_dds_loopback PRIVATE skinwbc_io)
target_compile_definitions(test_dds_loopback PRIVATE SKINWBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# docs/protocol.md is generated from the definition; the committed copy must match.
add_test(NAME protocol_doc_up_to_date
         COMMAND ${CMAKE_COMMAND} -DPROTOGEN=$<TARGET_FILE:skinwbc-protogen> -DDOC=${PROJECT_SOURCE_DIR}/docs/protocol.md
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/protocol.md -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc.cmake)
set_tests_properties(protocol_doc_up_to_date PROPERTIES LABELS protocol)

# --- firmware (host-run) -----------------------------------------------------------------------------
skinwbc_gtest(test_firmware firmware unit/firmware/fixed_test.cpp unit/firmware/skin_app_test.cpp unit/firmware/loop_test.cpp
              unit/firmware/ft_app_test.cpp unit/firmware/stm32_drivers_test.cpp unit/firmware/bootloader_test.cpp
              unit/firmware/checklist_board_test.cpp)
target_link_libraries(test_firmware PRIVATE skinwbc_firmware)
target_include_directories(test_firmware PRIVATE ${PROJECT_SOURCE_DIR}/boards/stm32l4 ${PROJECT_SOURCE_DIR}/host/io/include)
skinwbc_strict(test_firmware)

# --- estimation -------------------------------------------------------------------------------------
skinwbc_gtest(test_estimation estimation unit/estimation/geometry_test.cpp unit/estimation/calibration_test.cpp
              unit/estimation/contacts_test.cpp unit/estimation/wrench_test.cpp unit/estimation/input_test.cpp
              unit/estimation/skin_files_test.cpp)
target_link_libraries(test_estimation PRIVATE skinwbc_estimation)
target_include_directories(test_estimation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/dynamics)
target_compile_definitions(test_estimation PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")
skinwbc_gtest(test_poke_recorder estimation unit/estimation/poke_recorder_test.cpp)
target_link_libraries(test_poke_recorder PRIVATE skinwbc_estimation skinwbc_common)
skinwbc_gtest(test_estimation_no_alloc estimation unit/estimation/no_alloc_test.cpp)
target_link_libraries(test_estimation_no_alloc PRIVATE skinwbc_estimation)
target_include_directories(test_estimation_no_alloc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/dynamics)
target_compile_definitions(test_estimation_no_alloc PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")
skinwbc_gtest(test_anchored_base estimation unit/estimation/anchored_base_test.cpp)
target_link_libraries(test_anchored_base PRIVATE skinwbc_estimation)
target_include_directories(test_anchored_base PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/dynamics)
target_compile_definitions(test_anchored_base PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")

# --- control ----------------------------------------------------------------------------------------
foreach(t control_test ch4_test no_alloc_test qp_test floating_test floating_tsid_test)
  skinwbc_gtest(test_${t} control unit/control/${t}.cpp)
  target_link_libraries(test_${t} PRIVATE skinwbc_control skinwbc_sim)  # sim: our simulator as the plant
  target_include_directories(test_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/dynamics)
  target_compile_definitions(test_${t} PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")
endforeach()

# --- scenarios (MuJoCo plant) -------------------------------------------------------------------------
skinwbc_gtest(test_forearm_force scenarios unit/scenarios/forearm_force_test.cpp)
target_link_libraries(test_forearm_force PRIVATE skinwbc_sim skinwbc_model)
target_compile_definitions(test_forearm_force PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")
skinwbc_gtest(test_controller_on_mujoco scenarios unit/scenarios/controller_on_mujoco_test.cpp)
target_link_libraries(test_controller_on_mujoco PRIVATE skinwbc_sim skinwbc_runtime)
target_compile_definitions(test_controller_on_mujoco PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots" SKINWBC_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/host/sim/scenarios")
skinwbc_gtest(test_scenario_file scenarios unit/scenarios/scenario_file_test.cpp unit/scenarios/scenario_baseline_test.cpp
              unit/scenarios/stance_test.cpp)
target_link_libraries(test_scenario_file PRIVATE skinwbc_sim)
target_compile_definitions(test_scenario_file PRIVATE SKINWBC_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/host/sim/scenarios" SKINWBC_HIL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/hil"
                           SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")
# skinwbc-sim is skinwbc-motor-sim as the plant simulator: MuJoCo unless told otherwise.
add_test(NAME sim_is_the_mujoco_plant COMMAND $<TARGET_FILE_DIR:skinwbc-motor-sim>/skinwbc-sim --help)
set_tests_properties(sim_is_the_mujoco_plant PROPERTIES LABELS scenarios PASS_REGULAR_EXPRESSION "The plant simulator.*--plant TEXT:\\{ours,mujoco\\}=mujoco")
# Every asserted bound of every scenario file within the rule of its committed baseline (3x, or 4 sigma).
add_test(NAME scenario_bounds_hold_baselines COMMAND skinwbc-scenario --check-bounds)
set_tests_properties(scenario_bounds_hold_baselines PROPERTIES LABELS scenarios)
# No robot's link or joint names in library code (the robots' URDFs give the names).
add_test(NAME no_robot_names_in_libraries COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_robot_names.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(no_robot_names_in_libraries PROPERTIES LABELS runtime)
# docs/architecture.md's checklist "A scenario", walked with a new file.
add_test(NAME checklist_scenario COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checklist_scenario.sh $<TARGET_FILE:skinwbc-scenario> ${PROJECT_SOURCE_DIR}/host/sim/scenarios)
set_tests_properties(checklist_scenario PROPERTIES LABELS scenarios)
# Every scenario file in direct mode, its metrics' bounds asserted by skinwbc-scenario (exit 1).
file(GLOB scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/host/sim/scenarios/*.yaml)
foreach(f ${scenario_files})
  get_filename_component(n ${f} NAME_WE)
  string(REPLACE "-" "_" n ${n})
  add_test(NAME scenario_direct_${n} COMMAND skinwbc-scenario ${f})
  set_tests_properties(scenario_direct_${n} PROPERTIES LABELS scenarios TIMEOUT 300)
endforeach()
skinwbc_gtest(test_sensor_path scenarios unit/scenarios/sensor_path_test.cpp)
target_link_libraries(test_sensor_path PRIVATE skinwbc_sim board_posix skinwbc_firmware)
target_compile_definitions(test_sensor_path PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")
skinwbc_gtest(test_plant scenarios unit/scenarios/plant_test.cpp unit/scenarios/hil_scores_test.cpp)
target_link_libraries(test_plant PRIVATE skinwbc_sim)
target_compile_definitions(test_plant PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")

# --- runtime ----------------------------------------------------------------------------------------
skinwbc_gtest(test_rt runtime unit/runtime/rt_test.cpp)
target_link_libraries(test_rt PRIVATE skinwbc_rt)
skinwbc_gtest(test_controller_loop runtime unit/runtime/controller_loop_test.cpp unit/runtime/config_schema_test.cpp)
target_link_libraries(test_controller_loop PRIVATE skinwbc_runtime skinwbc_sim)
target_compile_definitions(test_controller_loop PRIVATE SKINWBC_HIL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/hil" SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots" SKINWBC_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/host/sim/scenarios")
# Every shipped controller configuration passes --check (the model, the boards, the taxel files).
# The bench's in tests/hil; the scenarios' beside them in host/sim/scenarios/controllers.
file(GLOB scenario_configs ${PROJECT_SOURCE_DIR}/host/sim/scenarios/controllers/*.yaml)
foreach(file ${CMAKE_CURRENT_SOURCE_DIR}/hil/controller-bench.yaml ${CMAKE_CURRENT_SOURCE_DIR}/hil/controller-ft-bench.yaml
        ${CMAKE_CURRENT_SOURCE_DIR}/hil/controller-full.yaml ${CMAKE_CURRENT_SOURCE_DIR}/hil/controller-demo.yaml ${scenario_configs})
  get_filename_component(c ${file} NAME_WE)
  add_test(NAME config_check_${c} COMMAND skinwbc-controller ${file} --check)
  set_tests_properties(config_check_${c} PROPERTIES LABELS runtime)  # its exit status: 0 only when the config is ok
endforeach()
# --interface: a robot's configuration (can0) on the bench's vcan0.
# The bus renamed, and the sensors on it with it (the F/T sensor's and the skin patch's bus: can0).
add_test(NAME config_check_interface_override COMMAND skinwbc-controller ${PROJECT_SOURCE_DIR}/host/sim/scenarios/controllers/controller-icub-forearm-force.yaml
                                                      --check --interface vcan0)
set_tests_properties(config_check_interface_override PROPERTIES LABELS runtime PASS_REGULAR_EXPRESSION
                     "ok \\(1 buses: vcan0, 11 motor boards, 1 F/T sensors, 1 skin patches")
skinwbc_gtest(test_config runtime unit/runtime/config_test.cpp unit/runtime/safety_test.cpp unit/runtime/sensor_hub_test.cpp)
target_link_libraries(test_config PRIVATE skinwbc_rt)
target_compile_definitions(test_config PRIVATE SKINWBC_HIL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/hil" SKINWBC_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/host/sim/scenarios")

# --- dynamics ---------------------------------------------------------------------------------------
find_package(mujoco REQUIRED)
skinwbc_gtest(test_dynamics dynamics unit/dynamics/mujoco_oracle_test.cpp unit/dynamics/identities_test.cpp
              unit/dynamics/urdf_errors_test.cpp unit/dynamics/no_alloc_test.cpp
              unit/dynamics/wrench_propagation_test.cpp unit/dynamics/urdf_sensors_test.cpp unit/dynamics/sin_cos_test.cpp)
target_link_libraries(test_dynamics PRIVATE skinwbc_model mujoco::mujoco tinyxml)  # tinyxml: the oracle's own read of the URDF
target_compile_definitions(test_dynamics PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")

# --- install + downstream find_package(skinwbc) -----------------------------------------------------
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/install-test)
add_test(NAME install_to_prefix COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
add_test(NAME consumer_configure
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer -B ${CMAKE_CURRENT_BINARY_DIR}/consumer -G Ninja
                 -DCMAKE_PREFIX_PATH=${prefix})
add_test(NAME consumer_build COMMAND ${CMAKE_COMMAND} --build ${CMAKE_CURRENT_BINARY_DIR}/consumer)
add_test(NAME consumer_run COMMAND ${CMAKE_CURRENT_BINARY_DIR}/consumer/consumer)
set_tests_properties(install_to_prefix PROPERTIES LABELS protocol FIXTURES_SETUP installed)
set_tests_properties(consumer_configure PROPERTIES LABELS protocol FIXTURES_REQUIRED installed FIXTURES_SETUP consumer_cfg)
set_tests_properties(consumer_build PROPERTIES LABELS protocol FIXTURES_REQUIRED consumer_cfg FIXTURES_SETUP consumer_bin)
set_tests_properties(consumer_run PROPERTIES LABELS protocol FIXTURES_REQUIRED consumer_bin)
add_test(NAME installed_tools_find_their_data COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_data.sh ${prefix})
set_tests_properties(installed_tools_find_their_data PROPERTIES LABELS runtime FIXTURES_REQUIRED installed)

# --- bad inputs: every tool on the corpus in tests/inputs (cases.txt), under a time and an
# address-space limit: a named error or the right result, never a signal, a hang or garbage.
set(corpus_path "$<TARGET_FILE_DIR:skinwbc-calibrate>:$<TARGET_FILE_DIR:skinwbc-skin-dataset>:$<TARGET_FILE_DIR:skinwbc-controller>:$<TARGET_FILE_DIR:skinwbc-scenario>:$<TARGET_FILE_DIR:skinwbc-image>:$<TARGET_FILE_DIR:skinwbc-flash>:$<TARGET_FILE_DIR:skinwbc-poke-sim>:$<TARGET_FILE_DIR:skinwbc-mjcf-twin>")
add_test(NAME bad_inputs_corpus
         COMMAND ${CMAKE_COMMAND} -E env "PATH=${corpus_path}:$ENV{PATH}"
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/inputs/run-corpus.sh ${CMAKE_CURRENT_SOURCE_DIR}/inputs/cases.txt)
set_tests_properties(bad_inputs_corpus PROPERTIES LABELS "fuzz;estimation" TIMEOUT 600)

# --- fuzz: clang + libFuzzer, built as an external project ------------------------------------------
find_program(CLANGXX clang++)
if(SKINWBC_FUZZ AND CLANGXX)
  include(ExternalProject)
  ExternalProject_Add(fuzzers
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
    BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/fuzz
    CMAKE_ARGS -G Ninja -DCMAKE_CXX_COMPILER=${CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON)
  set(SKINWBC_FUZZ_SECONDS 7 CACHE STRING "Seconds per fuzz target in make test")
  foreach(t fuzz_can_dispatch fuzz_skin_assembler fuzz_ft_assembler fuzz_config fuzz_skin_files fuzz_urdf fuzz_scenario fuzz_image)
    set(area protocol)
    set(seeds "")
    if(t STREQUAL "fuzz_config")
      set(area runtime)
      set(seeds _config)
    elseif(t STREQUAL "fuzz_skin_files")
      set(area estimation)
      set(seeds _skin_files)
    elseif(t STREQUAL "fuzz_urdf")
      set(area dynamics)
      set(seeds _urdf)
    elseif(t STREQUAL "fuzz_scenario")
      set(area scenarios)
      set(seeds _scenario)
    elseif(t STREQUAL "fuzz_image")
      set(area flash)
      set(seeds _image)
    endif()
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz/corpus/${t})
    add_test(NAME ${t}
             COMMAND ${CMAKE_CURRENT_BINARY_DIR}/fuzz/${t} -max_total_time=${SKINWBC_FUZZ_SECONDS} -rss_limit_mb=2048
                     -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/fuzz/corpus/${t} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds${seeds})
    set_tests_properties(${t} PROPERTIES LABELS "${area};fuzz" TIMEOUT 120)
  endforeach()
elseif(SKINWBC_FUZZ)
  skinwbc_tests_dropped("clang++ not found: fuzz targets are not built (toolchain/install-deps installs clang)")
endif()

# --- firmware cross builds, and on-target programs under QEMU checked against the host build -----------
foreach(p protocol_vectors skin_pipeline ft_pipeline)
  add_executable(${p}_host firmware/${p}.cpp firmware/host_platform.cpp)
  target_include_directories(${p}_host PRIVATE firmware)
  target_link_libraries(${p}_host PRIVATE skinwbc_firmware)
  skinwbc_strict(${p}_host)
endforeach()

find_program(ARM_GXX arm-none-eabi-g++)
find_program(QEMU_ARM qemu-system-arm)
if(SKINWBC_CROSS_CHECKS AND ARM_GXX AND QEMU_ARM)
  include(ExternalProject)
  foreach(fw fw-arm fw-qemu)
    if(fw STREQUAL fw-qemu)
      set(qemu ON)
    else()
      set(qemu OFF)
    endif()
    ExternalProject_Add(${fw}
      SOURCE_DIR ${PROJECT_SOURCE_DIR}
      BINARY_DIR ${PROJECT_BINARY_DIR}/${fw}
      CMAKE_ARGS -G Ninja --toolchain ${PROJECT_SOURCE_DIR}/toolchain/arm-none-eabi.cmake
                 -DCMAKE_BUILD_TYPE=MinSizeRel -DSKINWBC_QEMU_TESTS=${qemu}
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON)
  endforeach()
  set(FWQ ${PROJECT_BINARY_DIR}/fw-qemu)
  foreach(app ${SKINWBC_BOARD_APPS})  # issue budget: 32 KiB flash, 8 KiB RAM, no heap
    add_test(NAME fw_budget_${app}_board
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/firmware/check-budget
                     ${PROJECT_BINARY_DIR}/fw-arm/boards/stm32l4/${app}_board_stm32l4.elf 32768 8192)
    set_tests_properties(fw_budget_${app}_board PROPERTIES LABELS firmware)
    add_test(NAME fw_budget_${app}_bootloader  # issue budget: 16 KiB flash
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/firmware/check-budget
                     ${PROJECT_BINARY_DIR}/fw-arm/boards/stm32l4/${app}_boot_stm32l4.elf 16384 8192)
    set_tests_properties(fw_budget_${app}_bootloader PROPERTIES LABELS "flash;firmware")
  endforeach()
  foreach(p protocol_vectors skin_pipeline ft_pipeline)
    add_test(NAME qemu_${p}_match_host
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/firmware/compare-with-host $<TARGET_FILE:${p}_host>
                     ${FWQ}/tests/firmware/${p}.elf)
    set_tests_properties(qemu_${p}_match_host PROPERTIES LABELS qemu)
  endforeach()
  set_tests_properties(qemu_protocol_vectors_match_host PROPERTIES LABELS "qemu;protocol")
elseif(SKINWBC_CROSS_CHECKS)
  skinwbc_tests_dropped("arm-none-eabi-g++ or qemu-system-arm missing: firmware cross builds and QEMU tests are skipped")
endif()
add_subdirectory(bench)
add_subdirectory(hil)

# The floor: at least this many tests are registered (ctest -N), so that a group dropped some other
# way (a glob that matches nothing, a discovery that finds no gtest) fails too. Raise it with the suite.
set(SKINWBC_TEST_FLOOR 325)
add_test(NAME test_count_floor
         COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DDIR=${PROJECT_BINARY_DIR} -DFLOOR=${SKINWBC_TEST_FLOOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_count.cmake)
set_tests_properties(test_count_floor PROPERTIES LABELS runtime)
