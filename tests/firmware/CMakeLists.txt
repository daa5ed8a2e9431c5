# On-target programs, built for QEMU mps2-an386 (fw-qemu preset) and checked against the host build.
if(CMAKE_CROSSCOMPILING AND SKINWBC_QEMU_TESTS)
  foreach(p protocol_vectors skin_pipeline ft_pipeline)
    skinwbc_qemu_executable(${p} ${p}.cpp)
    target_link_libraries(${p} PRIVATE skinwbc_firmware)
    add_test(NAME qemu_${p} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-qemu $<TARGET_FILE:${p}>)
    set_tests_properties(qemu_${p} PROPERTIES LABELS qemu)
  endforeach()
endif()
