# The host build's instruction set. SKINWBC_HOST_ARCH=auto (the default): -march=x86-64-v3 (AVX2,
# FMA; Intel since 2013, AMD since 2015) when the compiler takes it and this machine runs it, else
# the compiler's default. An empty value: the compiler's default; anything else: that -march.
# Eigen's fixed-size types change their alignment with AVX, so the flag is also an INTERFACE option
# of skinwbc_host_arch, which every exported library links: a consumer builds as we did.
# Measured (docs/benchmarks.md): FloatingTsid on iCub 15.9 -> 14.8 us a step, 31.7 -> 24.4 us with
# the QP; crba 4.1 -> 3.6 us. A fixed level, not -march=native: the same code, so the same figures,
# on every machine that builds it.
set(SKINWBC_HOST_ARCH "auto" CACHE STRING "-march of the host build: auto (x86-64-v3 where it runs), empty (the compiler's default), or a value")

set(skinwbc_march "")
if(SKINWBC_HOST_ARCH STREQUAL "auto")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
    check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") && __builtin_cpu_supports(\"bmi2\") ? 0 : 1; }"
                          SKINWBC_X86_64_V3_RUNS)
    unset(CMAKE_REQUIRED_FLAGS)
    if(SKINWBC_X86_64_V3_RUNS)
      set(skinwbc_march "x86-64-v3")
    endif()
  endif()
elseif(NOT SKINWBC_HOST_ARCH STREQUAL "")
  set(skinwbc_march "${SKINWBC_HOST_ARCH}")
endif()

add_library(skinwbc_host_arch INTERFACE)
if(skinwbc_march)
  message(STATUS "skinwbc: host code built with -march=${skinwbc_march}")
  target_compile_options(skinwbc_host_arch INTERFACE $<$<COMPILE_LANGUAGE:CXX,C>:-march=${skinwbc_march}>)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX,C>:-march=${skinwbc_march}>)
else()
  message(STATUS "skinwbc: host code built for the compiler's default instruction set")
endif()
install(TARGETS skinwbc_host_arch EXPORT skinwbcTargets)
