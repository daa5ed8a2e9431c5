add_executable(skinwbc-poke-sim main.cpp)
target_link_libraries(skinwbc-poke-sim PRIVATE skinwbc_sim skinwbc_estimation skinwbc_io skinwbc_rt skinwbc_cli)
target_compile_options(skinwbc-poke-sim PRIVATE -Wall -Wextra -Werror)
install(TARGETS skinwbc-poke-sim)
