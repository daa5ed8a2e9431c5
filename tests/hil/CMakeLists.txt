# The vcan HIL bench: real SocketCAN inside User-Mode Linux.
add_executable(skinwbc-uml-poweroff poweroff.cpp)
install(TARGETS skinwbc-uml-poweroff)

add_executable(hil_board_rates board_rates.cpp)
target_link_libraries(hil_board_rates PRIVATE board_posix)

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
else()
  message(WARNING "linux.uml not found: HIL tests are skipped (toolchain/install-deps installs user-mode-linux)")
endif()
