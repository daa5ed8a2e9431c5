find_package(mujoco REQUIRED)
add_executable(skinwbc-mjcf-twin main.cpp)
target_link_libraries(skinwbc-mjcf-twin PRIVATE mujoco::mujoco skinwbc_cli)
install(TARGETS skinwbc-mjcf-twin)
