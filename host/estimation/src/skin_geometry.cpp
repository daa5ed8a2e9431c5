#include "skinwbc/estimation/skin_geometry.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <cstdio>

#include "text_lines.hpp"

namespace skinwbc::estimation {

using text::at;
using text::clean_line;

std::vector<Taxel> parse_taxels(std::istream& in, const std::string& origin, std::vector<std::string>* warnings) {
  std::vector<Taxel> out;
  std::string line;
  int rescaled = 0;
  double shortest = 1, longest = 1;
  bool icub_header = false;
  for (int no = 1; std::getline(in, line); ++no) {
    clean_line(line);
    std::istringstream ls(line);
    std::string first;
    if (!(ls >> first)) continue;  // blank
    // iCub's positions files (skinGui/skinManager): "name", "spatial_sampling" and "taxel2Repr"
    // lines, then the taxels after "[calibration]".
    if (out.empty() && !icub_header && (first == "name" || first == "spatial_sampling" || first == "taxel2Repr")) continue;
    if (first == "[calibration]") {
      if (!out.empty() || icub_header) throw EstimationError(at(origin, no) + "'[calibration]' after the taxels");
      icub_header = true;
      continue;
    }
    ls.str(line);
    ls.clear();
    double x[6];
    int k = 0;
    while (k < 6 && ls >> x[k]) ++k;
    std::string rest;
    ls.clear();
    if (k != 6 || (ls >> rest)) throw EstimationError(at(origin, no) + "expected 'x y z nx ny nz', got '" + line + "'");
    Taxel t{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}};
    if (!t.p.allFinite() || !t.n.allFinite()) throw EstimationError(at(origin, no) + "not a finite number");
    if (std::abs(t.p.maxCoeff()) > 10 || std::abs(t.p.minCoeff()) > 10)
      throw EstimationError(at(origin, no) + "a position more than 10 m from the link: not metres?");
    if (out.size() >= static_cast<std::size_t>(kMaxTaxels))
      throw EstimationError(at(origin, no) + "more than " + std::to_string(kMaxTaxels) + " taxels");
    if (t.p.isZero(0) && t.n.isZero(0)) {  // iCub's convention: a line of zeros is no taxel
      out.push_back(t);
      continue;
    }
    const double len = t.n.norm();
    if (len < 0.1) throw EstimationError(at(origin, no) + "the normal has length " + std::to_string(len) + ": no direction");
    if (std::abs(len - 1.0) > 0.01) ++rescaled, shortest = std::min(shortest, len), longest = std::max(longest, len);
    if (std::abs(len - 1.0) > 1e-12) t.n /= len;  // a unit normal as it is: read back exactly
    out.push_back(t);
  }
  if (out.empty()) throw EstimationError(origin + ": no taxels (an empty taxel file)");
  if (rescaled && warnings) {
    char b[160];
    std::snprintf(b, sizeof b, "%s: %d normals are not unit length (%.2f to %.2f): normalised", origin.c_str(), rescaled, shortest, longest);
    warnings->push_back(b);
  }
  return out;
}

std::vector<Taxel> read_taxel_file(const std::string& path, std::vector<std::string>* warnings) {
  std::ifstream in(path);
  if (!in) throw EstimationError(path + ": cannot open the taxel file");
  return parse_taxels(in, path, warnings);
}

void write_taxels(std::ostream& out, const std::vector<Taxel>& taxels) {
  out << std::setprecision(9);
  for (const auto& t : taxels) out << t.p.x() << ' ' << t.p.y() << ' ' << t.p.z() << ' ' << t.n.x() << ' ' << t.n.y() << ' ' << t.n.z() << '\n';
}

void write_taxel_file(const std::string& path, const std::vector<Taxel>& taxels) {
  std::ofstream out(path);
  if (!out) throw EstimationError(path + ": cannot write the taxel file");
  write_taxels(out, taxels);
  if (!out) throw EstimationError(path + ": write failed");
}

std::vector<MeshTriangle> parse_mesh(std::istream& in, const std::string& origin) {
  std::vector<MeshTriangle> mesh;
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    clean_line(line);
    std::istringstream ls(line);
    std::string first;
    if (!(ls >> first)) continue;
    ls.seekg(0);
    MeshTriangle t;
    for (auto& v : t.v)
      if (!(ls >> v.x() >> v.y() >> v.z()) || !v.allFinite()) throw EstimationError(at(origin, no) + "expected 9 finite numbers");
    std::string extra;
    if (ls >> extra) throw EstimationError(at(origin, no) + "more than 9 numbers");
    for (const auto& v : t.v)
      if (v.cwiseAbs().maxCoeff() > 10) throw EstimationError(at(origin, no) + "a vertex more than 10 m from the link: not metres?");
    const double area = 0.5 * (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]).norm();
    if (!(area > 1e-12)) throw EstimationError(at(origin, no) + "the triangle has no area");
    if (mesh.size() >= static_cast<std::size_t>(kMaxMeshTriangles))
      throw EstimationError(at(origin, no) + "more than " + std::to_string(kMaxMeshTriangles) + " triangles");
    mesh.push_back(t);
  }
  if (mesh.empty()) throw EstimationError(origin + ": no triangles (an empty mesh)");
  return mesh;
}

std::vector<MeshTriangle> read_mesh_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw EstimationError(path + ": cannot open the mesh");
  return parse_mesh(in, path);
}

void write_mesh(std::ostream& out, const std::vector<MeshTriangle>& mesh) {
  out << std::setprecision(9);
  for (const auto& t : mesh) {
    for (std::size_t i = 0; i < t.v.size(); ++i) out << (i ? " " : "") << t.v[i].x() << ' ' << t.v[i].y() << ' ' << t.v[i].z();
    out << '\n';
  }
}

void write_mesh_file(const std::string& path, const std::vector<MeshTriangle>& mesh) {
  std::ofstream out(path);
  if (!out) throw EstimationError(path + ": cannot write the mesh");
  write_mesh(out, mesh);
  if (!out) throw EstimationError(path + ": write failed");
}

std::array<Eigen::Vector2d, kTaxelsPerModule> module_layout() {
  const double h = kTaxelPitch;
  const Eigen::Vector2d e1(h, 0), e2(h / 2, h * std::sqrt(3.0) / 2);
  const Eigen::Vector2d centroid = (4 * e1 + 4 * e2) / 3.0;  // of the lattice triangle (0,0), (4,0), (0,4)
  std::array<Eigen::Vector2d, kTaxelsPerModule> out;
  int k = 0;
  for (int b = 0; b <= 4; ++b)
    for (int a = 0; a + b <= 4; ++a) {
      const bool corner = (a == 0 && b == 0) || (a == 4 && b == 0) || (a == 0 && b == 4);
      if (!corner) out[static_cast<std::size_t>(k++)] = a * e1 + b * e2 - centroid;
    }
  return out;
}

Vector3 closest_point(const MeshTriangle& t, const Vector3& x) {
  // Ericson, Real-Time Collision Detection, 5.1.5: by Voronoi region.
  const Vector3 &a = t.v[0], &b = t.v[1], &c = t.v[2];
  const Vector3 ab = b - a, ac = c - a, ap = x - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector3 bp = x - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vector3 cp = x - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

Vector3 project_to_mesh(const std::vector<MeshTriangle>& mesh, const Vector3& x, int* triangle) {
  Vector3 best = x;
  double bd = 1e300;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const Vector3 p = closest_point(mesh[i], x);
    const double d = (p - x).squaredNorm();
    if (d < bd) bd = d, best = p, triangle ? (void)(*triangle = static_cast<int>(i)) : void();
  }
  return best;
}

SkinPatch make_forearm_patch(const std::string& frame) {
  CylinderPatchSpec spec;
  spec.name = spec.frame = frame;
  return make_cylinder_patch(spec);
}

SkinPatch read_skin_patch(const std::string& taxels, const std::string& cover, const std::string& frame, std::vector<std::string>* warnings) {
  SkinPatch patch;
  patch.name = patch.frame = frame;
  patch.taxels = read_taxel_file(taxels, warnings);
  if (!cover.empty()) patch.mesh = read_mesh_file(cover);
  return patch;
}

SkinPatch make_cylinder_patch(const CylinderPatchSpec& spec) {
  const double R = spec.radius, h = kTaxelPitch, height = 2 * std::sqrt(3.0) * h;  // of the lattice triangle
  SkinPatch patch;
  patch.name = spec.name;
  patch.frame = spec.frame;
  // Flat patch coordinates (s along the circumference, z along the axis) -> the cylinder.
  auto on_cylinder = [&](double s, double z) {
    const double th = s / R;
    return Taxel{{R * std::cos(th), R * std::sin(th), z}, {std::cos(th), std::sin(th), 0}};
  };
  const auto layout = module_layout();
  // Strips of alternating up/down triangles, 3 pitches apart (edge taxels 4.8 mm from the next
  // module's), the strips 1.2 pitches apart; each strip starts opposite to the one before.
  struct Place {
    double s, z;
    bool up;
  };
  std::vector<Place> places;
  const double pitch = 3 * h, row = height + 1.2 * h;
  const int strips = static_cast<int>(spec.modules_per_strip.size());
  for (int r = 0; r < strips; ++r) {
    const int n = spec.modules_per_strip[static_cast<std::size_t>(r)];
    const double zc = spec.z_centre + (0.5 * (strips - 1) - r) * row;
    for (int k = 0; k < n; ++k) {
      const bool up = (k + r) % 2 == 0;
      places.push_back({(k - 0.5 * (n - 1)) * pitch, zc + (up ? -height / 6 : height / 6), up});
    }
  }
  double smin = 1e9, smax = -1e9, zmin = 1e9, zmax = -1e9;
  for (const auto& pl : places)
    for (const auto& l : layout) {
      const double s = pl.s + l.x(), z = pl.z + (pl.up ? l.y() : -l.y());
      patch.taxels.push_back(on_cylinder(s, z));
      smin = std::min(smin, s), smax = std::max(smax, s), zmin = std::min(zmin, z), zmax = std::max(zmax, z);
    }
  if (smax - smin + 0.016 > 2 * M_PI * R) throw EstimationError("the patch does not fit around the cylinder");
  // The cover's mesh: a grid of ~4 mm cells on the cylinder, two triangles each, 8 mm margin.
  const double margin = 0.008, cell = 0.004;
  const int ns = static_cast<int>(std::ceil((smax - smin + 2 * margin) / cell)), nz = static_cast<int>(std::ceil((zmax - zmin + 2 * margin) / cell));
  auto vertex = [&](int i, int j) { return on_cylinder(smin - margin + i * cell, zmin - margin + j * cell).p; };
  for (int i = 0; i < ns; ++i)
    for (int j = 0; j < nz; ++j) {
      patch.mesh.push_back({{vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)}});
      patch.mesh.push_back({{vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)}});
    }
  return patch;
}

}  // namespace skinwbc::estimation
