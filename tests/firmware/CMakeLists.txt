# On-target programs, built for QEMU mps2-an386 (fw-qemu preset) and checked against the host build.
if(CMAKE_CROSSCOMPILING AND SKINWBC_QEMU_TESTS)
  skinwbc_qemu_executable(protocol_vectors protocol_vectors.cpp)
  add_test(NAME qemu_protocol_vectors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-qemu $<TARGET_FILE:protocol_vectors>)
  set_tests_properties(qemu_protocol_vectors PROPERTIES LABELS qemu)
endif()
