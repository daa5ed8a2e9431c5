#include "skinwbc/rt/periodic.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace skinwbc::rt {

std::vector<std::string> configure_current_thread(const RtOptions& o) {
  std::vector<std::string> warnings;
  prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);  // wake on time, not up to 50 µs late (normal threads)
  if (o.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    warnings.push_back(std::string("mlockall not permitted (") + std::strerror(errno) + "): page faults may delay the loop");
  if (o.priority > 0) {
    sched_param p{};
    p.sched_priority = o.priority;
    if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p); rc != 0)
      warnings.push_back("SCHED_FIFO priority " + std::to_string(o.priority) + " not permitted (" + std::strerror(rc) +
                         "): running at normal priority");
  }
  if (o.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(o.cpu, &set);
    if (const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set); rc != 0)
      warnings.push_back("cannot pin to CPU " + std::to_string(o.cpu) + " (" + std::strerror(rc) + ")");
  }
  return warnings;
}

ThreadRt current_thread_rt() {
  ThreadRt r;
  int policy = 0;
  sched_param p{};
  if (pthread_getschedparam(pthread_self(), &policy, &p) == 0) r.fifo = policy == SCHED_FIFO, r.priority = p.sched_priority;
  if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f))
      if (std::strncmp(line, "VmLck:", 6) == 0) r.locked_kb = std::strtol(line + 6, nullptr, 10);
    std::fclose(f);
  }
  return r;
}

}  // namespace skinwbc::rt
