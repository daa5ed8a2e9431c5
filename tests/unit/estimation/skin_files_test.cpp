// iCub's skin files read natively: the real positions files and skinGui layouts of the right arm,
// forearm and hand, against golden values counted from the files by Python (its own split of the
// lines, not our reader); a positions file written and read back exactly; the patch's slots mapped
// to the boards' CAN addresses; bad files refused with file and line. And the DH frame checked
// against the geometry of another source: icub-models' URDF puts a frame at each skin triangle.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "skinwbc/estimation/skin_files.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc::estimation;

namespace {
const std::string kSkin = SKINWBC_ROBOTS_DIR "/icub/skin/";

std::string error_of(const std::string& text, bool layout) {
  std::istringstream in(text);
  try {
    if (layout) parse_skingui_layout(in, "t.ini");
    else parse_skin_positions(in, "t.txt");
  } catch (const EstimationError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(IcubSkinFiles, TheForearmsPositionsAsTheFileHasThem) {
  std::vector<std::string> warnings;
  const SkinPositions p = read_skin_positions(kSkin + "positions/right_forearm_V2.txt", &warnings);
  EXPECT_EQ(p.name, "r_forearm");
  EXPECT_EQ(p.spatial_sampling, "taxel");
  ASSERT_EQ(p.taxels.size(), 384u);  // 32 triangles of 12: two boards
  EXPECT_EQ(p.present(), 240);       // 24 triangles of 10 taxels (2 thermal pads each)
  ASSERT_EQ(p.taxel2repr.size(), 384u);
  EXPECT_EQ(std::count_if(p.taxel2repr.begin(), p.taxel2repr.end(), [](int r) { return r < 0; }), 144);
  EXPECT_EQ(std::set<int>(p.taxel2repr.begin(), p.taxel2repr.end()).size(), 25u);  // 24 centres and -1
  EXPECT_EQ(p.taxel2repr[0], 3);
  EXPECT_EQ(p.taxel2repr[6], -1);
  EXPECT_EQ(p.taxels[0].p, Vector3(-0.0285, 0.0669, -0.0235));
  EXPECT_NEAR(p.taxels[0].n.norm(), 1, 1e-15);
  for (int s = 0; s < 384; ++s)
    EXPECT_EQ(SkinPositions::absent(p.taxels[static_cast<std::size_t>(s)]), p.taxel2repr[static_cast<std::size_t>(s)] < 0) << s;
}

TEST(IcubSkinFiles, TheOtherPartsRead) {
  const SkinPositions arm = read_skin_positions(kSkin + "positions/right_arm.txt");
  EXPECT_EQ(arm.name, "r_upper_arm");
  EXPECT_EQ(arm.taxels.size(), 768u);
  EXPECT_EQ(arm.present(), 350);
  EXPECT_EQ(arm.taxel2repr.size(), 960u);  // longer than its slots, as the file has it
  EXPECT_EQ(arm.taxels[24].p, Vector3(0.036635, 0.086727, -0.072649));
  const SkinPositions hand = read_skin_positions(kSkin + "positions/right_hand_V2_1.txt");
  EXPECT_EQ(hand.name, "r_hand");
  EXPECT_EQ(hand.taxels.size(), 192u);
  EXPECT_EQ(hand.present(), 48);
  std::vector<std::string> warnings;
  const SkinPositions mesh = read_skin_positions(kSkin + "positions/right_forearm_mesh.txt", &warnings);
  EXPECT_EQ(mesh.present(), 276);
  ASSERT_EQ(warnings.size(), 1u);  // its normals are 0.61-1.0 long
  EXPECT_NE(warnings[0].find("not unit length"), std::string::npos);
}

TEST(IcubSkinFiles, WrittenAndReadBackExactly) {
  for (const char* f : {"right_forearm_V2", "right_arm", "right_hand_V2_1"}) {
    SCOPED_TRACE(f);
    const SkinPositions p = read_skin_positions(kSkin + "positions/" + f + ".txt");
    std::stringstream s;
    write_skin_positions(s, p);
    const SkinPositions q = parse_skin_positions(s, "written");
    EXPECT_EQ(q.name, p.name);
    EXPECT_EQ(q.spatial_sampling, p.spatial_sampling);
    EXPECT_EQ(q.taxel2repr, p.taxel2repr);
    ASSERT_EQ(q.taxels.size(), p.taxels.size());
    for (std::size_t k = 0; k < p.taxels.size(); ++k) EXPECT_TRUE(q.taxels[k].p == p.taxels[k].p && q.taxels[k].n == p.taxels[k].n) << k;
  }
  // A plain taxel file gets the header skinManager needs.
  SkinPositions plain;
  plain.taxels = {Taxel{{0.01, 0.02, 0.03}, {0, 0, 1}}, Taxel{{0, 0, 0}, {0, 0, 0}}};
  std::stringstream s;
  write_skin_positions(s, plain);
  EXPECT_EQ(s.str(), "name\tskin\nspatial_sampling\ttaxel\n[calibration]\n0.01\t0.02\t0.03\t0\t0\t1\n0\t0\t0\t0\t0\t0\n");
}

TEST(IcubSkinFiles, TheForearmsLayoutAndItsBoards) {
  const SkinGuiLayout l = read_skingui_layout(kSkin + "skinGui/right_forearm_V2.ini");
  EXPECT_EQ(l.boards, (std::vector<int>{13, 12}));
  EXPECT_EQ(l.can_device, "cfw2can");
  EXPECT_EQ(l.can_device_num, 8);
  EXPECT_EQ(l.robot_part, "right_forearm");
  EXPECT_EQ(l.width, 500);
  EXPECT_EQ(l.height, 400);
  ASSERT_EQ(l.elements.size(), 24u);
  const SkinGuiElement& e = l.elements[0];
  EXPECT_EQ(e.type, "triangle_10pad");
  EXPECT_EQ(e.number, 0);
  EXPECT_EQ(e.x, 100.0);
  EXPECT_EQ(e.y, -20.0);
  EXPECT_EQ(e.orientation_deg, 30.0);
  EXPECT_EQ(e.gain, 5.0);
  EXPECT_TRUE(e.mirror);
  EXPECT_EQ(e.layout, -1);
  EXPECT_FALSE(std::find_if(l.elements.begin(), l.elements.end(), [](const SkinGuiElement& x) { return x.number == 16; })->mirror);
  EXPECT_EQ(l.board_of(0), 13);
  EXPECT_EQ(l.board_of(15), 13);
  EXPECT_EQ(l.board_of(16), 12);
  EXPECT_EQ(l.board_of(32), -1);
  EXPECT_TRUE(compare_skin_files(read_skin_positions(kSkin + "positions/right_forearm_V2.txt"), l).empty());
}

TEST(IcubSkinFiles, TheArmsAndHandsLayoutsWithTheirFlaws) {
  std::vector<std::string> warnings;
  const SkinGuiLayout arm = read_skingui_layout(kSkin + "skinGui/right_arm_V2_7.ini", &warnings);
  EXPECT_EQ(arm.boards, (std::vector<int>{8, 9, 10, 11}));
  EXPECT_EQ(arm.elements.size(), 35u);  // 43 lines, 8 of them repeated word for word
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("8 triangles drawn twice, the same way"), std::string::npos);
  EXPECT_TRUE(compare_skin_files(read_skin_positions(kSkin + "positions/right_arm.txt"), arm).empty());
  const SkinGuiLayout hand = read_skingui_layout(kSkin + "skinGui/right_hand_V2_1.ini");
  EXPECT_EQ(hand.boards, (std::vector<int>{14}));
  ASSERT_EQ(hand.elements.size(), 6u);
  EXPECT_EQ(hand.elements[0].type, "palmR");
  EXPECT_EQ(hand.elements[0].number, 8);
  EXPECT_EQ(hand.elements[0].gain, 4.0);
  EXPECT_EQ(hand.elements[0].layout, 0);
  // The hand's files disagree: fingertips 0-4 drawn with no taxels, triangles 9-11 not drawn.
  const auto d = compare_skin_files(read_skin_positions(kSkin + "positions/right_hand_V2_1.txt"), hand);
  EXPECT_EQ(d.size(), 8u);
  EXPECT_NE(std::find(d.begin(), d.end(), "triangle 0 is drawn but has no taxel"), d.end());
  EXPECT_NE(std::find(d.begin(), d.end(), "triangle 9 has taxels but is not drawn"), d.end());
}

TEST(IcubSkinFiles, BadFilesAreRefusedWithFileAndLine) {
  const std::string taxel = "\n[calibration]\n0 0 0 0 0 1\n";
  EXPECT_NE(error_of("name r\ntaxel2Repr 3 3" + taxel, false).find("t.txt:2: taxel2Repr is a list in parentheses"), std::string::npos);
  EXPECT_NE(error_of("taxel2Repr ( 3 x )" + taxel, false).find("t.txt:1: taxel2Repr: 'x' is not an integer"), std::string::npos);
  EXPECT_NE(error_of("spatial_sampling pixel" + taxel, false).find("t.txt:1: spatial_sampling is 'taxel' or 'triangle'"), std::string::npos);
  EXPECT_NE(error_of("name\n" + taxel, false).find("t.txt:1: 'name' without a value"), std::string::npos);
  EXPECT_NE(error_of("name r" + taxel + "name s\n", false).find("t.txt:4:"), std::string::npos);  // a header after the taxels
  const std::string head = "cardid 3 4\n[SENSORS]\n";
  EXPECT_EQ(error_of(head + "triangle_10pad 31 0 0 0 5 1\n", true), "no error");
  EXPECT_NE(error_of(head + "triangle_10pad 32 0 0 0 5 1\n", true).find("t.ini:3: triangle 32: no board reads it (2 boards of 16)"),
            std::string::npos);
  EXPECT_NE(error_of(head + "triangle_10pad 1 0 0 0 5\n", true).find("t.ini:3: expected 'type number x y orientation gain mirror"),
            std::string::npos);
  EXPECT_NE(error_of(head + "triangle_10pad 1 0 0 0 5 2\n", true).find("t.ini:3:"), std::string::npos);  // mirror is 0 or 1
  EXPECT_NE(error_of(head + "t 1 0 0 0 5 1\nt 1 0 9 0 5 1\n", true).find("t.ini:4: triangle 1 drawn twice, differently"), std::string::npos);
  EXPECT_NE(error_of(head + "t 1 0 0 0 5 1 0 7\n", true).find("t.ini:3: after the mirror flag only a layout number"), std::string::npos);
  EXPECT_NE(error_of("cardid 3 15\n", true).find("t.ini:1: cardid: '15' is not a board's CAN address (1-14)"), std::string::npos);
  EXPECT_NE(error_of("cardid 3 3\n", true).find("t.ini:1: cardid: address 3 twice"), std::string::npos);
  EXPECT_NE(error_of("[SENSORS]\n", true).find("t.ini:1: [SENSORS] before 'cardid'"), std::string::npos);
  EXPECT_NE(error_of("robotPart x\n", true).find("t.ini: no 'cardid' line"), std::string::npos);
}

// iCub's tools give the taxels in r_forearm_dh_frame. Taken through the URDF's placement of that
// frame, each triangle's centroid (its 10 taxels, from icub-main's positions file) lands on the
// frame r_forearm_skin_K that icub-models' URDF puts at triangle K, with K's normal along that
// frame's z: the same 24 triangles, each within 2.6 mm (under half a taxel pitch). Read in the
// forearm link's own frame instead, they miss by centimetres.
TEST(IcubSkinFiles, TheForearmsTaxelsSitOnTheUrdfsSkinFrames) {
  const skinwbc::model::Model m = skinwbc::model::model_from_urdf_file(SKINWBC_ROBOTS_DIR "/icub/iCubGazeboV2_7.urdf");
  const SkinPositions p = read_skin_positions(kSkin + "positions/right_forearm_V2.txt");
  const auto miss = [&](const std::string& frame) {
    const auto& dh = m.frames[static_cast<std::size_t>(m.frame_id(frame))];
    double worst = 0;
    int triangles = 0;
    for (int k = 0; k < static_cast<int>(p.taxels.size()) / kTaxelsPerModule; ++k) {
      Vector3 c = Vector3::Zero(), n = Vector3::Zero();
      int count = 0;
      for (int s = k * kTaxelsPerModule; s < (k + 1) * kTaxelsPerModule; ++s)
        if (const Taxel& t = p.taxels[static_cast<std::size_t>(s)]; !SkinPositions::absent(t)) c += t.p, n += t.n, ++count;
      const std::string name = "r_forearm_skin_" + std::to_string(k);
      const bool framed = std::any_of(m.frames.begin(), m.frames.end(), [&](const auto& f) { return f.name == name; });
      EXPECT_EQ(framed, count > 0) << name;
      if (!framed || count == 0) continue;
      const auto& f = m.frames[static_cast<std::size_t>(m.frame_id(name))];
      EXPECT_EQ(f.body, dh.body) << name;
      worst = std::max(worst, (dh.placement.act(c / count) - f.placement.p).norm());
      EXPECT_GT((f.placement.R.transpose() * dh.placement.R * n.normalized()).z(), 0.99) << name << " in " << frame;
      ++triangles;
    }
    EXPECT_EQ(triangles, 24);
    return worst;
  };
  EXPECT_LT(miss("r_forearm_dh_frame"), 0.0027);  // 2.60 mm measured
}

TEST(IcubSkinFiles, InTheWrongFrameTheyMiss) {  // the check above can fail
  const skinwbc::model::Model m = skinwbc::model::model_from_urdf_file(SKINWBC_ROBOTS_DIR "/icub/iCubGazeboV2_7.urdf");
  const SkinPositions p = read_skin_positions(kSkin + "positions/right_forearm_V2.txt");
  const auto& f = m.frames[static_cast<std::size_t>(m.frame_id("r_forearm_skin_0"))];
  Vector3 c = Vector3::Zero();
  int n = 0;
  for (int s = 0; s < kTaxelsPerModule; ++s)  // triangle 0's taxels, read as if in the forearm link's frame
    if (!SkinPositions::absent(p.taxels[static_cast<std::size_t>(s)])) c += p.taxels[static_cast<std::size_t>(s)].p, ++n;
  ASSERT_EQ(n, 10);
  EXPECT_GT((c / n - f.placement.p).norm(), 0.02);
}
