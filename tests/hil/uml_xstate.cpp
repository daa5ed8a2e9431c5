// LD_PRELOAD for linux.uml (tests/hil/uml-run): Debian's UML 6.1 keeps a guest process's FPU
// state in a fixed 2696-byte XSAVE buffer (x87 to AVX-512 and PKRU). On a host whose XSAVE area is
// larger (AMX tiles: 11008 bytes), the host kernel refuses PTRACE_SETREGSET(NT_X86_XSTATE) of
// anything but its full size (EFAULT), and the guest's init dies at its first context switch
// ("ptrace set fp regs failed, errno = 14"). Here the buffer is padded to the host's size with
// zeros: components past UML's buffer (AMX) are absent from its XSTATE_BV, so the kernel keeps
// them in their initial state, and no guest can enable AMX. A matching host passes straight through.
#include <dlfcn.h>
#include <elf.h>
#include <sys/ptrace.h>
#include <sys/types.h>
#include <sys/uio.h>

#include <cstdarg>
#include <cstdint>
#include <cstring>

namespace {
using PtraceFn = long (*)(int, pid_t, void*, void*);
std::size_t g_full = 0;                  // the host's XSAVE size, from the first GETREGSET
alignas(64) unsigned char g_buf[65536];  // UML calls ptrace from one thread
}  // namespace

extern "C" long ptrace(enum __ptrace_request req, ...) noexcept {
  va_list ap;
  va_start(ap, req);
  const pid_t pid = va_arg(ap, pid_t);
  void* addr = va_arg(ap, void*);
  void* data = va_arg(ap, void*);
  va_end(ap);
  static const auto real = reinterpret_cast<PtraceFn>(dlsym(RTLD_NEXT, "ptrace"));
  if (req == PTRACE_SETREGSET && reinterpret_cast<std::uintptr_t>(addr) == NT_X86_XSTATE && data) {
    const auto* iov = static_cast<const iovec*>(data);
    if (!g_full) {
      iovec g{g_buf, sizeof g_buf};
      if (real(PTRACE_GETREGSET, pid, addr, &g) == 0) g_full = g.iov_len;
    }
    if (g_full > iov->iov_len && g_full <= sizeof g_buf) {
      std::memset(g_buf, 0, g_full);
      std::memcpy(g_buf, iov->iov_base, iov->iov_len);
      iovec s{g_buf, g_full};
      return real(PTRACE_SETREGSET, pid, addr, &s);
    }
  }
  return real(static_cast<int>(req), pid, addr, data);
}
