#include <cstdio>

#include "skinwbc/io/dds.hpp"
#include "skinwbc/proto/codec.hpp"

int main() {
  using namespace skinwbc::proto;
  const auto f = encode(Sync{42}, kHostAddress);
  const auto d = f ? decode<Sync>(*f) : skinwbc::unexpected(Error::none);
  std::printf("consumer: %s %u %s\n", f ? "ok" : "fail", d ? d->msg.cycle : 0u, skinwbc::msg::Topic<skinwbc::msg::FtWrench>::name);
  return d && d->msg.cycle == 42 ? 0 : 1;
}
