add_executable(skinwbc-motor-sim main.cpp)
target_link_libraries(skinwbc-motor-sim PRIVATE skinwbc_control skinwbc_io skinwbc_rt skinwbc_sim skinwbc_cli)
install(TARGETS skinwbc-motor-sim)
# skinwbc-sim: the same program as the plant simulator ([scenarios]), --plant mujoco by default.
add_custom_command(TARGET skinwbc-motor-sim POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E create_symlink skinwbc-motor-sim $<TARGET_FILE_DIR:skinwbc-motor-sim>/skinwbc-sim)
install(FILES $<TARGET_FILE_DIR:skinwbc-motor-sim>/skinwbc-sim TYPE BIN)
