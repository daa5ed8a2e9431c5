// iCub's own skin files (robotology/icub-main, app/skinGui/conf), read and written natively:
//   positions/*.txt  skinManager's and skinGui's taxel positions: `name`, `spatial_sampling`,
//                    `taxel2Repr ( ... )`, then `[calibration]` and one `x y z nx ny nz` line per
//                    taxel slot (metres, the part's DH frame); an all-zero line is a slot with no
//                    taxel (or a thermal pad).
//   skinGui/*.ini    skinGui's drawing of a patch: its boards (`cardid`, CAN addresses in the
//                    patch's order) and, per triangle (or fingertip, palm), its number, 2-D
//                    position, orientation, gain and mirror flag.
// A patch's slot s is read by board cardid[s / 192], as triangle (s % 192) / 12 of that board:
// an MTB reads 16 triangles of 12 taxels, and skinManager joins the boards in cardid's order.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "skinwbc/estimation/skin_geometry.hpp"

namespace skinwbc::estimation {

inline constexpr int kTrianglesPerBoard = 16;
inline constexpr int kSlotsPerBoard = kTrianglesPerBoard * kTaxelsPerModule;  // 192

struct SkinPositions {
  std::string name;              // the part (skinGui names it after the link; "" in a plain taxel file)
  std::string spatial_sampling;  // "taxel" or "triangle" ("" when the file has none)
  std::vector<int> taxel2repr;   // per slot, its representative slot; < 0: none (may be empty)
  std::vector<Taxel> taxels;     // per slot; p = n = 0: no taxel there
  int present() const;           // slots with a taxel
  static bool absent(const Taxel& t) { return t.p.isZero(0) && t.n.isZero(0); }
};

// Errors (EstimationError, naming file and line): a header line after the taxels, a taxel2Repr
// that is not a parenthesised list of integers, a spatial_sampling other than taxel or triangle,
// and whatever parse_taxels refuses. A file without the header reads as a plain taxel file.
SkinPositions parse_skin_positions(std::istream& in, const std::string& origin, std::vector<std::string>* warnings = nullptr);
SkinPositions read_skin_positions(const std::string& path, std::vector<std::string>* warnings = nullptr);
// The header (name "skin" when empty, spatial_sampling "taxel" when empty, taxel2Repr when there
// is one), [calibration], then a line a slot: what parse_skin_positions reads back exactly.
void write_skin_positions(std::ostream& out, const SkinPositions& p);
void write_skin_positions_file(const std::string& path, const SkinPositions& p);

struct SkinGuiElement {
  std::string type;  // triangle_10pad, fingertip2R, palmR, ...
  int number = 0;    // the triangle's number in the patch (slots 12 number .. 12 number + 11)
  double x = 0, y = 0, orientation_deg = 0, gain = 0;
  bool mirror = false;
  int layout = -1;  // the optional eighth column (skinGui's layout number); -1 when absent
};
struct SkinGuiLayout {
  std::vector<int> boards;  // cardid: the CAN addresses, in the patch's order
  std::string can_device, robot_part;
  int can_device_num = -1, width = 0, height = 0;
  std::vector<SkinGuiElement> elements;
  // The CAN address of the board that reads triangle `number`; -1 when no board does.
  int board_of(int number) const;
};
// Errors (EstimationError, file and line): no cardid, an address that is not a board's (1-14),
// an element line that is not `type number x y orientation gain mirror [layout]`, a number drawn
// twice differently, a number that no board reads. A line repeated word for word is read once,
// with a warning.
SkinGuiLayout parse_skingui_layout(std::istream& in, const std::string& origin, std::vector<std::string>* warnings = nullptr);
SkinGuiLayout read_skingui_layout(const std::string& path, std::vector<std::string>* warnings = nullptr);

// Where a positions file and its layout disagree, one line each (empty: they agree): slots
// beyond the boards, triangles drawn that have no taxel, triangles with taxels that are not drawn.
std::vector<std::string> compare_skin_files(const SkinPositions& p, const SkinGuiLayout& l);

}  // namespace skinwbc::estimation
