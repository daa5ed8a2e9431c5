// Bad inputs to the estimation's file formats (taxel files, meshes, poke datasets) and options: a
// clear error naming file and line, or a defined result with a warning (issue [inputs]).
#include <gtest/gtest.h>

#include <sstream>

#include "skinwbc/estimation/poke_dataset.hpp"

using namespace skinwbc::estimation;

namespace {
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const EstimationError& e) {
    return e.what();
  }
  return "no error";
}
std::string dataset_error(const std::string& text) {
  return error_of([&] {
    std::istringstream in(text);
    read_dataset(in, "d.txt");
  });
}
const std::string kHeader = "skinwbc-pokes 1\nrobot r\nsensor s\nskin k\ntaxels 4\njoints 1 j0\n";
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(TaxelFileInput, ReadsIcubsPositionsFileAndNormalisesItsNormalsWithAWarning) {
  std::istringstream in(
      "name    r_forearm\nspatial_sampling     taxel\ntaxel2Repr (  3  3 -1 )\n[calibration]\n"
      "-0.031  0.075 -0.008 -0.600 -0.054 -0.068\n0 0 0 0 0 0\n-0.030 0.070 -0.005 0 0 1\n");
  std::vector<std::string> warnings;
  const auto t = parse_taxels(in, "icub.txt", &warnings);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NEAR(t[0].n.norm(), 1.0, 1e-12);
  EXPECT_NEAR(t[0].n.x(), -0.6 / Vector3(-0.6, -0.054, -0.068).norm(), 1e-12);
  EXPECT_TRUE(t[1].n.isZero(0));  // no taxel, kept as the file's convention
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(has(warnings[0], "icub.txt: 1 normals are not unit length (0.61 to 1.00)")) << warnings[0];
}

TEST(TaxelFileInput, BadFilesAreNamedErrors) {
  auto err = [](const std::string& text) {
    return error_of([&] {
      std::istringstream in(text);
      parse_taxels(in, "t.txt");
    });
  };
  EXPECT_TRUE(has(err(""), "t.txt: no taxels")) << err("");
  EXPECT_TRUE(has(err("# only a comment\n\n"), "t.txt: no taxels"));
  EXPECT_EQ(err("0 0 0 0 0 1\r\n0.01 0 0 0 0 1\r\n"), "no error");  // CRLF
  EXPECT_TRUE(has(err("0 0 0.01 0 0 0\n"), "t.txt:1: the normal has length 0"));
  EXPECT_TRUE(has(err("0 0 0 0 0 1\n5000 0 0 0 0 1\n"), "t.txt:2: a position more than 10 m"));
  EXPECT_TRUE(has(err("0 0 0 0 0 1\n[calibration]\n0 0 0 0 0 1\n"), "t.txt:2: '[calibration]' after the taxels"));
  EXPECT_TRUE(has(err("name x\n0 0 0 0 0 1\nname y\n"), "t.txt:3: expected 'x y z nx ny nz'"));
}

TEST(MeshFileInput, BadFilesAreNamedErrors) {
  auto err = [](const std::string& text) {
    return error_of([&] {
      std::istringstream in(text);
      parse_mesh(in, "m.txt");
    });
  };
  EXPECT_TRUE(has(err(""), "m.txt: no triangles"));
  EXPECT_EQ(err("0 0 0 1 0 0 0 1 0\r\n"), "no error");
  EXPECT_TRUE(has(err("0 0 0 1 0 0 0 1 0\n0 0 0 1 0 0 2 0 0\n"), "m.txt:2: the triangle has no area"));
  EXPECT_TRUE(has(err("0 0 0 1 0 0 0 1e9 0\n"), "m.txt:1: a vertex more than 10 m"));
}

TEST(DatasetInput, ACrlfFileReadsAsItsUnixTwin) {
  const std::string unix_text = kHeader + "e 0 0.1 1 2 3 0.1 0.2 0.3 0\ne 0 0.1 1 2 3 0.1 0.2 0.3 2 0:12 3:40\n";
  std::string crlf;
  for (char c : unix_text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  std::istringstream a(unix_text), b(crlf);
  const PokeDataset da = read_dataset(a, "u"), db = read_dataset(b, "w");
  ASSERT_EQ(da.events.size(), db.events.size());
  EXPECT_EQ(db.skin_frame, "k");
  EXPECT_EQ(db.events[1].taxels, da.events[1].taxels);
}

TEST(DatasetInput, CountsAndIdsOutOfBoundsAreNamedAtTheirLine) {
  const std::string ok = "e 0 0.1 1 2 3 0.1 0.2 0.3 0\n";
  EXPECT_TRUE(has(dataset_error("skinwbc-pokes 1\nrobot r\nsensor s\nskin k\ntaxels -1\njoints 0\n"), "d.txt:5: bad taxel count '-1'"));
  EXPECT_TRUE(has(dataset_error("skinwbc-pokes 1\nrobot r\nsensor s\nskin k\ntaxels 4000000000\njoints 0\n"), "d.txt:5: bad taxel count"));
  EXPECT_TRUE(has(dataset_error("skinwbc-pokes 1\nrobot r\nsensor s\nskin k\ntaxels 4\njoints -3\n"), "d.txt:6: bad joint count '-3'"));
  EXPECT_TRUE(has(dataset_error(kHeader + "e 99999999999 0.1 1 2 3 0.1 0.2 0.3 0\n"), "d.txt:7: bad dataset id"));
  EXPECT_TRUE(has(dataset_error(kHeader + ok + "e 2 0.1 1 2 3 0.1 0.2 0.3 0\n"), "d.txt:8: dataset 2 after dataset 0"));
  EXPECT_TRUE(has(dataset_error(kHeader + "e 0 0.1 1 2 3 0.1 0.2 0.3 -2\n"), "d.txt:7: bad active-taxel count '-2'"));
  EXPECT_TRUE(has(dataset_error(kHeader + "e 0 0.1 1 2 3 0.1 0.2 0.3 2 1:5 1:6\n"), "d.txt:7: taxel 1 twice"));
  EXPECT_TRUE(has(dataset_error(kHeader + "e 0 0.1 1 2 3 0.1 0.2 0.3 1 4:5\n"), "d.txt:7: bad 'taxel:value' pair '4:5'"));
  EXPECT_TRUE(has(dataset_error(kHeader + "e 0 0.1 1 2 3 0.1 0.2 0.3 1 2:5x\n"), "d.txt:7: bad 'taxel:value' pair '2:5x'"));
  EXPECT_TRUE(has(dataset_error(kHeader + "e 0 nan 1 2 3 0.1 0.2 0.3 0\n"), "d.txt:7: bad joint position"));
}

TEST(DatasetInput, ATruncatedFileIsNamedAndAWholeOneIsNot) {
  const std::string whole = kHeader + "e 0 0.1 1 2 3 0.1 0.2 0.3 1 2:120\n";
  EXPECT_EQ(dataset_error(whole), "no error");
  // Cut inside the last value: "2:12" would pass as a value on its own.
  EXPECT_TRUE(has(dataset_error(whole.substr(0, whole.size() - 2)), "d.txt:7: the file ends inside this line"));
  EXPECT_TRUE(has(dataset_error("skinwbc-pokes 1\r\nrobot r\n"), "d.txt:3: missing 'sensor' line"));
  EXPECT_TRUE(has(dataset_error("skinwbc-pokes 2\n"), "d.txt:1: not a version 1 poke dataset (version '2')"));
}

TEST(PokeSimulatorInput, AbsurdOptionsAreRefusedByName) {
  PokeSimulatorOptions o;
  EXPECT_TRUE(has(error_of([&] { check_options(o); }), "sensor_frame"));  // no robot's arm by default
  o.sensor_frame = "s";
  EXPECT_TRUE(has(error_of([&] { check_options(o); }), "j0-j3"));
  const PokeSimulatorOptions named = [] {
    PokeSimulatorOptions n;
    n.sensor_frame = "s", n.joints = {"a", "b", "c", "d"};
    return n;
  }();
  o = named;
  EXPECT_EQ(error_of([&] { check_options(o); }), "no error");
  o.pokes_per_minute = 1e9;
  EXPECT_TRUE(has(error_of([&] { check_options(o); }), "pokes_per_minute"));
  o = named;
  o.force_noise = std::nan("");
  EXPECT_TRUE(has(error_of([&] { check_options(o); }), "force_noise"));
  o = named;
  o.force_max = 1;  // below force_min
  EXPECT_TRUE(has(error_of([&] { check_options(o); }), "force_max"));
}
