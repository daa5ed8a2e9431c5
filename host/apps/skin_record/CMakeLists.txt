add_executable(skinwbc-skin-record main.cpp)
target_link_libraries(skinwbc-skin-record PRIVATE skinwbc_estimation skinwbc_io skinwbc_rt skinwbc_sim skinwbc_common skinwbc_cli)
target_compile_options(skinwbc-skin-record PRIVATE -Wall -Wextra -Werror)
install(TARGETS skinwbc-skin-record)
