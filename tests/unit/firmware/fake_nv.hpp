#pragma once
#include <cstring>
#include <vector>

struct FakeNv {
  std::vector<std::uint8_t> mem = std::vector<std::uint8_t>(1024, 0xFF);
  bool read(std::uint8_t* b, std::size_t n) { return n <= mem.size() ? (std::memcpy(b, mem.data(), n), true) : false; }
  bool write(const std::uint8_t* b, std::size_t n) { return n <= mem.size() ? (std::memcpy(mem.data(), b, n), true) : false; }
  std::size_t capacity() { return mem.size(); }
};
