// Line helpers for the estimation library's text readers. Private to the library.
#pragma once
#include <string>

namespace skinwbc::estimation::text {
// A text line without its comment and a CR of a CRLF file.
inline void clean_line(std::string& line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
}
inline std::string at(const std::string& origin, int no) { return origin + ":" + std::to_string(no) + ": "; }
}  // namespace skinwbc::estimation::text
