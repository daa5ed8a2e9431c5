// Skin geometry (ch. 2): taxels (position and normal in a link frame), triangle modules of 12
// taxels, and the triangle surface mesh of a skin patch. The taxel file is iCub's format: one line
// "x y z nx ny nz" per taxel, metres, in the link frame.
#pragma once
#include <array>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "skinwbc/model/spatial.hpp"

namespace skinwbc::estimation {

using model::Matrix3;
using model::Vector3;
using model::Vector6;

struct EstimationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int kTaxelsPerModule = 12;
inline constexpr double kTaxelPitch = 0.0055;  // m, between neighbouring taxel centres

struct Taxel {
  Vector3 p = Vector3::Zero();
  Vector3 n = Vector3::UnitZ();  // outward surface normal
};

struct MeshTriangle {
  std::array<Vector3, 3> v;
  Vector3 centroid() const { return (v[0] + v[1] + v[2]) / 3.0; }
};

// A skin patch on one link: module k holds taxels 12k .. 12k + 11.
struct SkinPatch {
  std::string name;
  std::string frame;  // the model frame the coordinates are in
  std::vector<Taxel> taxels;
  std::vector<MeshTriangle> mesh;
  int modules() const { return static_cast<int>(taxels.size()) / kTaxelsPerModule; }
};

// The point of the triangle nearest to x.
Vector3 closest_point(const MeshTriangle& t, const Vector3& x);
// The nearest point of the mesh to x, and that triangle's index.
Vector3 project_to_mesh(const std::vector<MeshTriangle>& mesh, const Vector3& x, int* triangle = nullptr);

// Taxel files: one line "x y z nx ny nz" a taxel; or iCub's positions files (skinGui/skinManager:
// "name", "spatial_sampling" and "taxel2Repr" lines, "[calibration]", then the taxel lines). Blank
// lines, '#' comments and CRLF ends are allowed; a line of six zeros is a taxel that is not there
// (iCub's convention). A normal that is not unit length is normalised, with one warning for the
// file; anything else that is not six finite numbers, an empty file, or more than kMaxTaxels
// taxels throws EstimationError naming file and line.
inline constexpr int kMaxTaxels = 65536;  // a dataset's taxel ids are 16 bits
std::vector<Taxel> parse_taxels(std::istream& in, const std::string& origin, std::vector<std::string>* warnings = nullptr);
std::vector<Taxel> read_taxel_file(const std::string& path, std::vector<std::string>* warnings = nullptr);
void write_taxels(std::ostream& out, const std::vector<Taxel>& taxels);
void write_taxel_file(const std::string& path, const std::vector<Taxel>& taxels);

// Mesh files (a skin patch's surface, the link's frame): one triangle a line, its three vertices'
// nine numbers; blank lines, '#' comments and CRLF ends are allowed; anything else (a triangle with
// no area, no triangle at all, more than kMaxMeshTriangles) throws EstimationError naming file
// and line.
inline constexpr int kMaxMeshTriangles = 1000000;
std::vector<MeshTriangle> parse_mesh(std::istream& in, const std::string& origin);
std::vector<MeshTriangle> read_mesh_file(const std::string& path);
void write_mesh(std::ostream& out, const std::vector<MeshTriangle>& mesh);
void write_mesh_file(const std::string& path, const std::vector<MeshTriangle>& mesh);

// A patch from a taxel file and, if cover is not empty, its cover's mesh, both in the model frame
// `frame` (the caller checks its model has it). The taxel reader's warnings are appended.
SkinPatch read_skin_patch(const std::string& taxels, const std::string& cover, const std::string& frame,
                          std::vector<std::string>* warnings = nullptr);

// The 12-taxel layout of one triangle module in its own plane (metres, centroid at the origin):
// a triangular lattice of pitch kTaxelPitch, four pitches a side, without its three corners.
std::array<Eigen::Vector2d, kTaxelsPerModule> module_layout();

// A patch on a cylinder about a link's z axis: strips of alternating up/down modules along the
// circumference (centred on the +x side), the strips stacked along z around z_centre; and a
// surface mesh of ~4 mm triangles covering it with a margin.
struct CylinderPatchSpec {
  std::string name, frame;  // the patch and the link frame it is in
  double radius = 0.032, z_centre = -0.10;
  std::vector<int> modules_per_strip = {4, 3};
};
SkinPatch make_cylinder_patch(const CylinderPatchSpec& spec);

// The generated forearm patch of §2.3 in `frame` (its name too): 7 modules (84 taxels) on a
// cylinder of radius 32 mm about the frame's z, on its +x side around z = -0.10 m.
SkinPatch make_forearm_patch(const std::string& frame);

}  // namespace skinwbc::estimation
