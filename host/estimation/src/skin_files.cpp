#include "skinwbc/estimation/skin_files.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>

#include "skinwbc/proto/can_frame.hpp"
#include "text_lines.hpp"

namespace skinwbc::estimation {

using text::at;
using text::clean_line;

int SkinPositions::present() const {
  return static_cast<int>(std::count_if(taxels.begin(), taxels.end(), [](const Taxel& t) { return !absent(t); }));
}

SkinPositions parse_skin_positions(std::istream& in, const std::string& origin, std::vector<std::string>* warnings) {
  SkinPositions p;
  std::stringstream all;
  all << in.rdbuf();
  std::string line;
  bool calibration = false;
  for (int no = 1; !calibration && std::getline(all, line); ++no) {
    clean_line(line);
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key)) continue;
    if (key == "[calibration]") {
      calibration = true;
    } else if (key == "name") {
      if (!(ls >> p.name)) throw EstimationError(at(origin, no) + "'name' without a value");
    } else if (key == "spatial_sampling") {
      if (!(ls >> p.spatial_sampling) || (p.spatial_sampling != "taxel" && p.spatial_sampling != "triangle"))
        throw EstimationError(at(origin, no) + "spatial_sampling is 'taxel' or 'triangle'");
    } else if (key == "taxel2Repr") {
      const auto open = line.find('('), close = line.find(')');
      if (open == std::string::npos || close == std::string::npos || close < open)
        throw EstimationError(at(origin, no) + "taxel2Repr is a list in parentheses: taxel2Repr ( 3 3 ... )");
      std::istringstream vs(line.substr(open + 1, close - open - 1));
      std::string v;
      while (vs >> v) {
        std::size_t used = 0;
        int r = 0;
        try {
          r = std::stoi(v, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != v.size()) throw EstimationError(at(origin, no) + "taxel2Repr: '" + v + "' is not an integer");
        p.taxel2repr.push_back(r);
      }
    } else {
      break;  // a plain taxel file: no header
    }
  }
  all.clear();
  all.seekg(0);
  p.taxels = parse_taxels(all, origin, warnings);  // skips the header it knows; refuses one after the taxels
  return p;
}

SkinPositions read_skin_positions(const std::string& path, std::vector<std::string>* warnings) {
  std::ifstream in(path);
  if (!in) throw EstimationError(path + ": cannot open the positions file");
  return parse_skin_positions(in, path, warnings);
}

void write_skin_positions(std::ostream& out, const SkinPositions& p) {
  out << "name\t" << (p.name.empty() ? "skin" : p.name) << "\nspatial_sampling\t" << (p.spatial_sampling.empty() ? "taxel" : p.spatial_sampling)
      << '\n';
  if (!p.taxel2repr.empty()) {
    out << "taxel2Repr\t(";
    for (int r : p.taxel2repr) out << ' ' << r;
    out << " )\n";
  }
  out << "[calibration]\n";
  char b[32];
  for (const auto& t : p.taxels)
    for (int k = 0; k < 6; ++k) {  // the shortest text that reads back to the same double
      const double v = k < 3 ? t.p[k] : t.n[k - 3];
      out.write(b, std::to_chars(b, b + sizeof b, v).ptr - b) << (k < 5 ? '\t' : '\n');
    }
}

void write_skin_positions_file(const std::string& path, const SkinPositions& p) {
  std::ofstream out(path);
  if (!out) throw EstimationError(path + ": cannot write the positions file");
  write_skin_positions(out, p);
  if (!out) throw EstimationError(path + ": write failed");
}

int SkinGuiLayout::board_of(int number) const {
  const int b = number / kTrianglesPerBoard;
  return number >= 0 && b < static_cast<int>(boards.size()) ? boards[static_cast<std::size_t>(b)] : -1;
}

SkinGuiLayout parse_skingui_layout(std::istream& in, const std::string& origin, std::vector<std::string>* warnings) {
  SkinGuiLayout l;
  std::string line;
  bool sensors = false;
  int repeated = 0;
  for (int no = 1; std::getline(in, line); ++no) {
    clean_line(line);
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key)) continue;
    const auto fail = [&](const std::string& why) { throw EstimationError(at(origin, no) + why); };
    if (key == "[SENSORS]") {
      if (l.boards.empty()) fail("[SENSORS] before 'cardid' (the boards' CAN addresses)");
      sensors = true;
    } else if (!sensors) {  // the header: key value(s); the keys skinGui reads, others kept out
      if (key == "cardid") {
        for (std::string v; ls >> v;) {
          std::size_t used = 0;
          int a = -1;
          try {
            a = std::stoi(v, &used);
          } catch (const std::exception&) {
            used = 0;
          }
          if (used != v.size() || a < proto::kMinBoardAddress || a > proto::kMaxBoardAddress)
            fail("cardid: '" + v + "' is not a board's CAN address (" + std::to_string(proto::kMinBoardAddress) + "-" +
                 std::to_string(proto::kMaxBoardAddress) + ")");
          if (std::find(l.boards.begin(), l.boards.end(), a) != l.boards.end()) fail("cardid: address " + v + " twice");
          l.boards.push_back(a);
        }
        if (l.boards.empty()) fail("cardid without an address");
      } else if (key == "CanDeviceName") {
        ls >> l.can_device;
      } else if (key == "CanDeviceNum") {
        if (!(ls >> l.can_device_num)) fail("CanDeviceNum is a number");
      } else if (key == "robotPart") {
        ls >> l.robot_part;
      } else if (key == "width" || key == "height") {
        if (!(ls >> (key == "width" ? l.width : l.height))) fail(key + " is a number");
      }
    } else {
      SkinGuiElement e;
      e.type = key;
      int mirror = 0;
      if (!(ls >> e.number >> e.x >> e.y >> e.orientation_deg >> e.gain >> mirror) || (mirror != 0 && mirror != 1))
        fail("expected 'type number x y orientation gain mirror [layout]', got '" + line + "'");
      e.mirror = mirror == 1;
      std::string rest;
      if (ls >> rest) {
        std::size_t used = 0;
        try {
          e.layout = std::stoi(rest, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != rest.size() || (ls >> rest)) fail("after the mirror flag only a layout number, got '" + line + "'");
      }
      if (e.number < 0 || l.board_of(e.number) < 0)
        fail("triangle " + std::to_string(e.number) + ": no board reads it (" + std::to_string(l.boards.size()) + " boards of " +
             std::to_string(kTrianglesPerBoard) + ")");
      if (const auto same = std::find_if(l.elements.begin(), l.elements.end(), [&](const SkinGuiElement& o) { return o.number == e.number; });
          same != l.elements.end()) {
        if (same->type != e.type || same->x != e.x || same->y != e.y || same->orientation_deg != e.orientation_deg || same->gain != e.gain ||
            same->mirror != e.mirror || same->layout != e.layout)
          fail("triangle " + std::to_string(e.number) + " drawn twice, differently");
        ++repeated;  // iCub's right_arm_V2_7.ini repeats 8 lines word for word
        continue;
      }
      l.elements.push_back(e);
    }
  }
  if (l.boards.empty()) throw EstimationError(origin + ": no 'cardid' line (the boards' CAN addresses)");
  if (repeated && warnings) warnings->push_back(origin + ": " + std::to_string(repeated) + " triangles drawn twice, the same way: read once");
  return l;
}

SkinGuiLayout read_skingui_layout(const std::string& path, std::vector<std::string>* warnings) {
  std::ifstream in(path);
  if (!in) throw EstimationError(path + ": cannot open the skinGui layout");
  return parse_skingui_layout(in, path, warnings);
}

std::vector<std::string> compare_skin_files(const SkinPositions& p, const SkinGuiLayout& l) {
  std::vector<std::string> out;
  const int slots = static_cast<int>(p.taxels.size()), capacity = kSlotsPerBoard * static_cast<int>(l.boards.size());
  if (slots > capacity)
    out.push_back(std::to_string(slots) + " slots, but " + std::to_string(l.boards.size()) + " boards read " + std::to_string(capacity));
  std::set<int> drawn;
  for (const auto& e : l.elements) drawn.insert(e.number);
  const int triangles = (slots + kTaxelsPerModule - 1) / kTaxelsPerModule;
  for (int k = 0; k < std::max(triangles, drawn.empty() ? 0 : *drawn.rbegin() + 1); ++k) {
    bool taxels = false;
    for (int s = k * kTaxelsPerModule; s < std::min(slots, (k + 1) * kTaxelsPerModule); ++s)
      taxels |= !SkinPositions::absent(p.taxels[static_cast<std::size_t>(s)]);
    if (drawn.count(k) && !taxels) out.push_back("triangle " + std::to_string(k) + " is drawn but has no taxel");
    if (!drawn.count(k) && taxels) out.push_back("triangle " + std::to_string(k) + " has taxels but is not drawn");
  }
  return out;
}

}  // namespace skinwbc::estimation
