// Skin spatial calibration (ch. 2): every taxel's position from poking events, the F/T wrench and
// the joint angles.
//   (a) the least-squares intersection of the force axes, (2.4)-(2.5);
//   (b) weighted by the taxel's share of the response, (2.6)-(2.7);
//   (c) in the skin's link frame, so that events from different arm poses combine, (2.8);
//   (d) constrained to the surface mesh, (2.9), on the triangles nearest the force axes;
//   (e) averaged over datasets, weighted by the summed weights (§2.3.2).
#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "skinwbc/estimation/ft_compensation.hpp"
#include "skinwbc/estimation/poke_dataset.hpp"

namespace skinwbc::estimation {

struct CalibrationOptions {
  int min_events = 3;              // per taxel, for an estimate
  int max_active = 6;              // events with more active taxels are dropped (double contacts)
  double axis_offset_max = 0.012;  // (2.3): |f.m| / |f|^2 above this (m) is no single pure force
  int candidate_triangles = 8;     // (2.9) is solved on this many triangles nearest the force axes
  double min_force = 0.5;          // N
  // §2.4 penalties, relative to a taxel's mean data weight.
  double smoothness_weight = 1.0, spacing_weight = 10.0;
};

struct TaxelEstimate {
  bool valid = false;
  Vector3 p = Vector3::Zero();
  double weight = 0;  // sum of the (2.6) weights of the events that made it
};

struct DatasetCalibration {
  int dataset = 0;
  int events_used = 0, events_dropped = 0;
  Vector6 offset = Vector6::Zero();  // the tare
  std::vector<TaxelEstimate> unconstrained, mesh;
};

// The normal equations of one taxel's weighted least squares, sum_r k_r^2 |A_r p - b_r|^2.
struct TaxelNormalEquations {
  Matrix3 H = Matrix3::Zero();
  Vector3 g = Vector3::Zero();
  double c = 0, weight = 0;
  int events = 0;
  void add(const Matrix3& A, const Vector3& b, double k) {
    H += k * k * A.transpose() * A;
    g += k * k * A.transpose() * b;
    c += k * k * b.squaredNorm();
    weight += k;
    ++events;
  }
  double cost(const Vector3& p) const { return p.dot(H * p) - 2 * g.dot(p) + c; }
};

// (2.9) on one triangle: the minimiser of the quadratic over the triangle (exact: interior
// stationary point, else the best of the three edges).
Vector3 minimise_on_triangle(const TaxelNormalEquations& ne, const MeshTriangle& t);

// §2.4's neighbours, from the geometry of a nominal layout (a taxel file: the design, or an earlier
// calibration), never from taxel numbers: pairs nearer than 1.5 x the layout's spacing (the median
// distance to a taxel's nearest distinct neighbour), and lines of three (j within 0.3 x the spacing
// of the midpoint of two of its neighbours).
struct NeighbourGraph {
  struct Pair {
    int i, k;
    double distance;  // in the layout, m
  };
  double spacing = 0;
  std::vector<Pair> pairs;
  std::vector<std::array<int, 3>> lines;
};
NeighbourGraph neighbours_from_layout(const std::vector<Taxel>& layout);

class SkinCalibrator {
 public:
  SkinCalibrator(const model::Model& m, const PokeDataset& meta, const std::vector<MeshTriangle>& mesh, CalibrationOptions o = {});

  // (a)-(d) on one dataset (one arm pose): tare from its rest samples, then every taxel.
  DatasetCalibration calibrate(const PokeDataset& d, int dataset);
  // (e): fold a dataset's estimates into the running weighted averages.
  void accumulate(const DatasetCalibration& r);
  const std::vector<TaxelEstimate>& averaged_unconstrained() const { return avg_unc_; }
  const std::vector<TaxelEstimate>& averaged_mesh() const { return avg_mesh_; }

  // Beyond (e): every dataset's normal equations summed (they share the link frame, (2.8)), one
  // solve over all events; unconstrained and (2.9).
  std::vector<TaxelEstimate> pooled_unconstrained() const;
  std::vector<TaxelEstimate> pooled_mesh() const;
  // §2.4's future work on the pooled equations: neighbouring taxels at their layout distance
  // (+-20 %) and a smooth surface (second differences along the layout's lines of three small), as
  // penalties, solved together by Gauss-Newton from the pooled unconstrained solution. Taxels in
  // no pair keep that solution.
  std::vector<TaxelEstimate> neighbour_constrained(const NeighbourGraph& graph, double smoothness = 1.0, double spacing = 10.0) const;

 private:
  const model::Model& m_;
  model::Data data_;
  int sensor_, skin_;
  const std::vector<MeshTriangle>& mesh_;
  CalibrationOptions o_;
  std::vector<TaxelEstimate> avg_unc_, avg_mesh_;
  std::vector<TaxelNormalEquations> pooled_;
  TaxelEstimate solve_mesh(const TaxelNormalEquations& n, const Vector3& start) const;
};

struct ErrorStats {
  bool run = false;  // the method ran (a mesh, a layout given) and was compared with a reference
  double mean = 0, std = 0, max = 0;
  int n = 0, missing = 0;
};
// Distances (m) of the valid estimates from the reference positions.
ErrorStats position_errors(const std::vector<TaxelEstimate>& est, const std::vector<Taxel>& reference);

// The whole procedure over every dataset of a recording, in order, with the error table when a
// reference is given (Fig. 2.6: per dataset; Fig. 2.9: cumulative after each).
struct CalibrationRow {
  int dataset = 0, events_used = 0, events_dropped = 0;
  ErrorStats unconstrained, mesh, cumulative_unconstrained, cumulative_mesh;
};
struct CalibrationReport {
  std::vector<CalibrationRow> rows;
  std::vector<TaxelEstimate> unconstrained, mesh;                                         // the final averages, (e)
  std::vector<TaxelEstimate> pooled_unconstrained, pooled_mesh, neighbour_constrained;    // beyond the thesis
  ErrorStats pooled_unconstrained_error, pooled_mesh_error, neighbour_constrained_error;  // with a reference
  std::vector<std::string> warnings;
};
// The mesh-constrained method runs with a mesh, the neighbour-constrained one with a layout; the
// others' ErrorStats are not run. Warnings (a mesh far from the estimates) go in the report.
inline constexpr double kMeshFarWarning = 0.020;  // m, the median distance of the estimates from the mesh
CalibrationReport run_calibration(const model::Model& m, const PokeDataset& d, const std::vector<MeshTriangle>& mesh,
                                  const std::vector<Taxel>* reference = nullptr, const std::vector<Taxel>* layout = nullptr,
                                  const CalibrationOptions& o = {}, const std::function<void(int dataset, int of)>& progress = {});

// Estimated taxels with normals for a taxel file: the normal of the nearest mesh triangle (outward
// as the reference or, without one, away from the mesh's centre), or +z without a mesh.
std::vector<Taxel> estimated_taxels(const std::vector<TaxelEstimate>& est, const std::vector<MeshTriangle>& mesh);

}  // namespace skinwbc::estimation
