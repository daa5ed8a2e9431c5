# The vcan HIL bench: real SocketCAN inside User-Mode Linux.
add_executable(skinwbc-uml-poweroff poweroff.cpp)
install(TARGETS skinwbc-uml-poweroff)
# linux.uml on hosts with a larger XSAVE area than UML 6.1 knows (AMX): see uml_xstate.cpp.
add_library(skinwbc_uml_xstate MODULE uml_xstate.cpp)
target_link_libraries(skinwbc_uml_xstate PRIVATE dl)
install(TARGETS skinwbc_uml_xstate DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/skinwbc)

add_executable(hil_board_rates board_rates.cpp)
add_executable(skinwbc-sync-master sync_master.cpp)
target_link_libraries(skinwbc-sync-master PRIVATE board_posix)
install(PROGRAMS skinwbc-bench uml-run uml-init bench-inner DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/skinwbc)
target_link_libraries(hil_board_rates PRIVATE board_posix)

# The HIL scripts' shell library itself (no bench needed).
add_test(NAME hil_lib_wait_for COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lib-test.sh)
set_tests_properties(hil_lib_wait_for PROPERTIES LABELS runtime TIMEOUT 30)

find_program(LINUX_UML linux.uml)
if(LINUX_UML)
  foreach(mode free lock)
    set(flag "")
    if(mode STREQUAL lock)
      set(flag --lock-step)
    endif()
    add_test(NAME hil_posix_boards_${mode}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/uml-run --timeout 120 --
                     $<TARGET_FILE:hil_board_rates> --skin-board $<TARGET_FILE:skinwbc-skin-board>
                     --ft-board $<TARGET_FILE:skinwbc-ft-board> --stimulus ${CMAKE_CURRENT_SOURCE_DIR}/stimulus_rates.txt ${flag})
    # RUN_SERIAL: a free-running bench measures timing, and two UML guests on 2 cores starve each other.
    set_tests_properties(hil_posix_boards_${mode} PROPERTIES LABELS "hil;firmware" TIMEOUT 180 RUN_SERIAL TRUE
                         ENVIRONMENT "SKINWBC_POWEROFF=$<TARGET_FILE:skinwbc-uml-poweroff>")
  endforeach()
  set(B ${PROJECT_BINARY_DIR})
  set(bench ${CMAKE_CURRENT_SOURCE_DIR}/skinwbc-bench --timeout 150)
  set(skin "skin=${B}/boards/posix/skinwbc-skin-board --address 2 --serial 100")
  set(ft "ft=${B}/boards/posix/skinwbc-ft-board --address 5 --serial 200")
  add_test(NAME hil_bench_discovery_params
           COMMAND ${bench} --start "${skin} --nv \$SKINWBC_BENCH_LOGS/skin.nv" --start "${ft}"
                   -- ${CMAKE_CURRENT_SOURCE_DIR}/scenario-params.sh)
  add_test(NAME hil_bench_missing_board COMMAND ${bench} --start ${skin} --start ${ft} -- ${CMAKE_CURRENT_SOURCE_DIR}/scenario-missing.sh)
  add_test(NAME hil_bench_bus_load COMMAND ${bench} --start "${ft} --lock-step" -- ${CMAKE_CURRENT_SOURCE_DIR}/scenario-busload.sh)
  add_test(NAME hil_bench_two_at_once COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenario-two-benches.sh)
  set(boot "${B}/boards/posix/skinwbc-posix-boot --board-type skin")
  foreach(a 4 5 6)
    set(boot${a} "boot${a}=${boot} --flash \$SKINWBC_BENCH_LOGS/b${a}.flash --address ${a} -- --address ${a} --serial ${a}")
  endforeach()
  set(s ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME hil_flash_upgrade COMMAND ${bench} --start ${boot4} -- ${s}/scenario-flash-upgrade.sh)
  add_test(NAME hil_flash_bad_images COMMAND ${bench} --start ${boot4} -- ${s}/scenario-flash-bad.sh)
  add_test(NAME hil_flash_power_loss COMMAND ${bench} --timeout 400 --start ${boot4} -- ${s}/scenario-flash-powerloss.sh)
  set(boot4_lossy "boot4=env SKINWBC_CAN_RX_DROP=0.05 ${boot} --flash \$SKINWBC_BENCH_LOGS/b4.flash --address 4 -- --address 4 --serial 4")
  add_test(NAME hil_flash_lossy_bus COMMAND ${bench} --start ${boot4_lossy} -- ${s}/scenario-flash-lossy.sh)
  add_test(NAME hil_flash_parallel COMMAND ${bench} --start ${boot4} --start ${boot5} --start ${boot6} -- ${s}/scenario-flash-parallel.sh)
  # The host controller over CAN with the simulated motor boards (lock step, the controller the SYNC master).
  # 200 ms: a true lock step runs at the plant's pace (tens of ms a cycle in a loaded UML guest)
  # The boards' watchdog as the configs' safety.motor_watchdog_ms: 200 ms (*-bench.yaml), 500 ms (the others).
  set(motor "motor=${B}/host/apps/motor_sim/skinwbc-motor-sim --addresses 6,7,8,9,10,11,12,13 --watchdog-ms 200 --arms-forward")
  set(motor500 "motor=${B}/host/apps/motor_sim/skinwbc-motor-sim --addresses 6,7,8,9,10,11,12,13 --watchdog-ms 500 --arms-forward")
  # The watchdog measured on the bus: the simulator the SYNC master, so SYNCs (and the boards'
  # faulted frames) go on once the controller is killed.
  set(controller "controller=${B}/host/apps/controller/skinwbc-controller ${s}/controller-bench.yaml --mode follow")
  add_test(NAME hil_controller_holds_and_watchdog
           COMMAND ${bench} --start "${motor} --sync-master --sync-timeout-ms 20" --start ${controller}
                   -- ${s}/scenario-controller.sh ${s}/controller-bench.yaml)
  add_test(NAME hil_controller_ft_safe_mode
           COMMAND ${bench} --start ${motor} --start "${ft} --lock-step"
                   --start "controller=${B}/host/apps/controller/skinwbc-controller ${s}/controller-ft-bench.yaml"
                   -- ${s}/scenario-controller-ft.sh)
  # The whole robot with DDS: skin and F/T boards, motors, the controller publishing; the monitor
  # must see every topic, a bad reference must be rejected. In lock step, and free-running (the
  # boards at their own rates, the motors at 200 Hz, the controller periodic at 100 Hz).
  set(full "${B}/host/apps/controller/skinwbc-controller ${s}/controller-full.yaml")
  set(skin_dds "skin=${B}/boards/posix/skinwbc-skin-board --address 2 --serial 100 --triangles 0x0003 --stimulus ${s}/controller-dds-skin")
  set(ft_dds "ft=${B}/boards/posix/skinwbc-ft-board --address 5 --serial 200 --stimulus ${s}/controller-dds-ft")
  # --timeout 300: a monitored span of 1300 cycles at UML's 35-100 Hz, then five DDS tool starts
  # (2-3 s each on an idle host, 15-20 s seen on a loaded one; a 150 s budget ran out once).
  add_test(NAME hil_controller_dds_lock_step
           COMMAND ${bench} --timeout 300 --start ${motor500} --start "${ft_dds}.txt --lock-step" --start "${skin_dds}.txt --lock-step"
                   --start "controller=${full}" -- ${s}/scenario-controller-dds.sh)
  add_test(NAME hil_controller_dds_free_running
           COMMAND ${bench} --timeout 300 --start "${motor500} --free-run-hz 1000" --start "${ft_dds}-free.txt" --start "${skin_dds}-free.txt"
                   --start "controller=${full} --mode periodic --rate-hz 100" -- ${s}/scenario-controller-dds.sh)
  # MuJoCo as the robot (skinwbc-motor-sim --plant mujoco), its skin and F/T physics through the
  # posix boards' own firmware: a bar pressed into the forearm.
  set(mujoco_motor "motor=${B}/host/apps/motor_sim/skinwbc-motor-sim --addresses 6,7,8,9,10,11,12,13 --watchdog-ms 500 --plant mujoco --sensors /skinwbc-sensors --skin-board 2 --ft-board 5 --truth \$SKINWBC_BENCH_LOGS/truth.csv")
  set(sensor_ft "ft=${B}/boards/posix/skinwbc-ft-board --address 5 --serial 200 --sensors /skinwbc-sensors --lock-step")
  set(sensor_skin "skin=${B}/boards/posix/skinwbc-skin-board --address 2 --serial 100 --triangles 0x007F --sensors /skinwbc-sensors --lock-step")
  add_test(NAME hil_sim_forearm_press
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/skinwbc-bench --timeout 220 --start "${mujoco_motor} --arms-forward --motor-cutoff-hz 0 --scene forearm-press"
                   --start ${sensor_ft} --start ${sensor_skin} --start "controller=${full}" -- ${s}/scenario-sim-forearm-press.sh)
  # The lock step's pairing through board stalls: the skin and F/T boards stopped in turn while the
  # controller runs; the SYNCs each answered must be those the controller filed their samples under.
  add_test(NAME hil_controller_sync_stalls
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/skinwbc-bench --timeout 220 --start "${mujoco_motor} --arms-forward --motor-cutoff-hz 0 --scene forearm-press"
                   --start ${sensor_ft} --start ${sensor_skin} --start "controller=${full}" -- ${s}/scenario-sync-stalls.sh)
  set_tests_properties(hil_controller_sync_stalls PROPERTIES LABELS "runtime;hil" TIMEOUT 300 RUN_SERIAL TRUE
                       ENVIRONMENT "SKINWBC_BIN=${B};SKINWBC_SYNC_DIGEST=200:1300")
  # Scenario forearm-force over vcan, from its file (host/sim/scenarios/forearm-force.yaml: the
  # bench's processes, the script, the bounds and tolerances): feedforward with the skin and with
  # the end-effector assumed (the skin run first), the skin board reset mid-run (a fault; the F/T
  # board's loss is hil_controller_ft_safe_mode), and parallel control (4.10) on the bar, its force
  # the F/T sensor's estimate.
  set(scenario $<TARGET_FILE:skinwbc-scenario>)
  set(scn ${PROJECT_SOURCE_DIR}/host/sim/scenarios)
  foreach(run skin no_skin skin_reset parallel)
    add_test(NAME hil_scenario_forearm_force_${run} COMMAND ${scenario} ${scn}/forearm-force.yaml --mode hil --run ${run})
  endforeach()
  # Scenario calibrate-skin (§2.3) from its file: the pokes of Table 2.1's poses through the skin
  # and F/T boards, recorded from the bus by skinwbc-skin-record, calibrated by skinwbc-calibrate.
  add_test(NAME hil_scenario_calibrate_skin COMMAND ${scenario} ${scn}/calibrate-skin.yaml --mode hil --run hil_rate)
  # Scenario wall-push (chapter 6, Test 3) from its file: the floating robot on MuJoCo's ground,
  # FloatingTsid over CAN; with 5 % of the frames the motor boards receive lost (SYNCs too: a short
  # SYNC timeout); and with the simulator as the lock step's clock (the controller following).
  add_test(NAME hil_scenario_wall_push COMMAND ${scenario} ${scn}/wall-push.yaml --mode hil --run nominal)
  add_test(NAME hil_scenario_wall_push_lossy COMMAND ${scenario} ${scn}/wall-push.yaml --mode hil --run lossy)
  add_test(NAME hil_scenario_wall_push_sim_master COMMAND ${scenario} ${scn}/wall-push.yaml --mode hil --run sim-master)
  # Scenario switch-support (chapter 6, Test 4) from its file: the script releases the right sole
  # and engages it again, FloatingTsid's QP over CAN, MuJoCo's floating robot standing on the ground.
  add_test(NAME hil_scenario_switch_support COMMAND ${scenario} ${scn}/switch-support-mujoco.yaml --mode hil --run nominal)
  # Test 3 on the real iCub (icub-wall-push-mujoco.yaml's hil): its floating twin as its 11 motor
  # boards, the shipped controller-icub-wall-push.yaml on the bench's vcan0.
  add_test(NAME hil_scenario_icub_wall_push COMMAND ${scenario} ${scn}/icub-wall-push-mujoco.yaml --mode hil --run nominal)
  # Test 1 on the real iCub (icub-balance-mujoco.yaml's hil): the side swing, the shipped
  # controller-icub-balance.yaml on the bench's vcan0.
  add_test(NAME hil_scenario_icub_balance COMMAND ${scenario} ${scn}/icub-balance-mujoco.yaml --mode hil --run side_swing_2cm)
  # §4.3.2 on the real iCub (icub-forearm-force.yaml's hil): its right forearm's real patch on the
  # two skin boards its .ini names, the F/T sensor r_arm_ft, with the skin and with the end-effector assumed.
  add_test(NAME hil_scenario_icub_forearm_force_skin COMMAND ${scenario} ${scn}/icub-forearm-force.yaml --mode hil --run skin)
  add_test(NAME hil_scenario_icub_forearm_force_no_skin COMMAND ${scenario} ${scn}/icub-forearm-force.yaml --mode hil --run no_skin)
  set_tests_properties(hil_sim_forearm_press hil_scenario_calibrate_skin hil_scenario_forearm_force_skin hil_scenario_forearm_force_no_skin
                       hil_scenario_forearm_force_skin_reset hil_scenario_forearm_force_parallel hil_scenario_wall_push hil_scenario_wall_push_lossy
                       hil_scenario_wall_push_sim_master hil_scenario_switch_support hil_scenario_icub_wall_push hil_scenario_icub_balance
                       hil_scenario_icub_forearm_force_skin hil_scenario_icub_forearm_force_no_skin PROPERTIES
                       LABELS "scenarios;hil" TIMEOUT 360 RUN_SERIAL TRUE ENVIRONMENT "SKINWBC_BIN=${B}")
  # Each keeps its run (build/host/tests/hil/kept/TEST): its hil-metrics.json are what
  # `skinwbc-scenario NAME --update-baseline --mode hil --results ...` takes, over repeated runs.
  set(kept ${CMAKE_CURRENT_BINARY_DIR}/kept)
  foreach(t hil_sim_forearm_press hil_scenario_calibrate_skin hil_scenario_forearm_force_skin hil_scenario_forearm_force_no_skin
            hil_scenario_forearm_force_skin_reset hil_scenario_forearm_force_parallel hil_scenario_wall_push hil_scenario_wall_push_lossy
            hil_scenario_wall_push_sim_master hil_scenario_switch_support hil_scenario_icub_wall_push hil_scenario_icub_balance
            hil_scenario_icub_forearm_force_skin hil_scenario_icub_forearm_force_no_skin)
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "SKINWBC_KEEP_RUN=${kept}/${t}")
  endforeach()
  # The self-test of the checks: one run of each scenario script is kept (SKINWBC_KEEP_RUN), and its
  # scoring run again on it without the bench (SKINWBC_RESCORE): as it is, it must pass; with the
  # scorers broken (SKINWBC_BREAK_SCORER: empty, past), it must fail (WILL_FAIL).
  foreach(k "forearm_force;hil_scenario_forearm_force_skin;forearm-force.yaml;skin;scenario-forearm-force.sh skin 3 feedforward"
            "wall_push;hil_scenario_wall_push;wall-push.yaml;nominal;scenario-wall-push.sh 9"
            "switch_support;hil_scenario_switch_support;switch-support-mujoco.yaml;nominal;scenario-switch-support.sh 12"
            "balance;hil_scenario_icub_balance;icub-balance-mujoco.yaml;side_swing_2cm;scenario-balance.sh 8 y 0.02"
            "calibrate_skin;hil_scenario_calibrate_skin;calibrate-skin.yaml;hil_rate;scenario-calibrate-skin.sh 20"
            "sim_forearm_press;hil_sim_forearm_press;;;scenario-sim-forearm-press.sh")
    list(GET k 0 name)
    list(GET k 1 source)
    list(GET k 2 file)
    list(GET k 3 run)
    list(GET k 4 script)
    separate_arguments(script)
    list(GET script 0 script0)
    list(REMOVE_AT script 0)
    set_property(TEST ${source} APPEND PROPERTY FIXTURES_SETUP kept_${name})
    set(env "SKINWBC_BIN=${B};SKINWBC_RESCORE=${kept}/${source};SKINWBC_HIL_RUN=${run}")
    if(file)
      set(env "${env};SKINWBC_SCENARIO=${scn}/${file}")
    endif()
    foreach(brk pass empty past)
      set(t hil_checks_fail_on_${name}_${brk})
      if(brk STREQUAL pass)
        set(t hil_checks_pass_on_${name})
      endif()
      add_test(NAME ${t} COMMAND ${s}/${script0} ${script})
      set_tests_properties(${t} PROPERTIES LABELS "scenarios;hil" TIMEOUT 120 FIXTURES_REQUIRED kept_${name} ENVIRONMENT "${env}")
      if(NOT brk STREQUAL pass)
        set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "SKINWBC_BREAK_SCORER=${brk}")
        set_tests_properties(${t} PROPERTIES WILL_FAIL TRUE)
      endif()
    endforeach()
  endforeach()
  set_tests_properties(hil_scenario_forearm_force_no_skin PROPERTIES DEPENDS hil_scenario_forearm_force_skin)
  set_tests_properties(hil_scenario_wall_push hil_scenario_wall_push_lossy hil_scenario_wall_push_sim_master hil_scenario_forearm_force_parallel
                       hil_scenario_switch_support hil_scenario_icub_wall_push hil_scenario_icub_balance PROPERTIES TIMEOUT 450)
  set_tests_properties(hil_controller_holds_and_watchdog hil_controller_ft_safe_mode PROPERTIES LABELS "runtime;hil" TIMEOUT 200
                       RUN_SERIAL TRUE ENVIRONMENT "SKINWBC_BIN=${B}")
  set_tests_properties(hil_controller_dds_lock_step hil_controller_dds_free_running PROPERTIES LABELS "runtime;hil" TIMEOUT 360
                       RUN_SERIAL TRUE ENVIRONMENT "SKINWBC_BIN=${B}")
  set_tests_properties(hil_flash_upgrade hil_flash_bad_images hil_flash_power_loss hil_flash_lossy_bus hil_flash_parallel
                       PROPERTIES LABELS "flash;hil" TIMEOUT 450 RUN_SERIAL TRUE
                       ENVIRONMENT "SKINWBC_BIN=${B};SKINWBC_POWEROFF=$<TARGET_FILE:skinwbc-uml-poweroff>")
  set_tests_properties(hil_bench_discovery_params hil_bench_missing_board hil_bench_bus_load hil_bench_two_at_once
                       PROPERTIES LABELS hil TIMEOUT 200 RUN_SERIAL TRUE
                       ENVIRONMENT "SKINWBC_BIN=${B};SKINWBC_POWEROFF=$<TARGET_FILE:skinwbc-uml-poweroff>")
else()
  skinwbc_tests_dropped("linux.uml not found: HIL tests are skipped (toolchain/install-deps installs user-mode-linux)")
endif()
