// Poking datasets for the skin spatial calibration (§2.2-2.3): per event the raw F/T wrench, the
// active taxels and the joint positions; and a simulator that generates them (§2.3's set-up).
#pragma once
#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "skinwbc/estimation/skin_geometry.hpp"
#include "skinwbc/model/model.hpp"

namespace skinwbc::estimation {

struct PokeEvent {
  int dataset = 0;                                             // the arm pose (Table 2.1 row, from 0)
  std::vector<double> q;                                       // the dataset's recorded joints, in PokeDataset::joints order
  Vector6 wrench = Vector6::Zero();                            // raw F/T measurement [f; m], sensor frame (N, N m)
  std::vector<std::pair<std::uint16_t, std::uint8_t>> taxels;  // active taxel index, compensated output
};

struct PokeDataset {
  std::string robot, sensor_frame, skin_frame;  // the model's name and frames (write_dataset refuses an empty one)
  int ntaxels = 0;
  std::vector<std::string> joints;  // joints whose positions each event records (the rest are 0)
  std::vector<PokeEvent> events;    // events with no active taxel are rest samples (for the tare)
  int datasets() const;
};

// Text format, one event a line (docs/estimation.md). Malformed input throws EstimationError
// naming the line: a count out of its bounds, dataset ids with a gap, a taxel twice in an event, a
// last line without its newline (a truncated file). CRLF ends are allowed.
inline constexpr int kMaxDatasets = 1000, kMaxDatasetJoints = 64;
inline constexpr std::size_t kMaxDatasetEvents = 10000000;
void write_dataset(std::ostream& out, const PokeDataset& d);
PokeDataset read_dataset(std::istream& in, const std::string& origin);
void write_dataset_file(const std::string& path, const PokeDataset& d);
PokeDataset read_dataset_file(const std::string& path);

// The model's joint-position vector for an event (recorded joints set, others 0).
Eigen::VectorXd event_configuration(const model::Model& m, const PokeDataset& d, const PokeEvent& e);

// The arm poses of Table 2.1 (j0..j4 in degrees) and their durations (min).
struct ArmPose {
  double j[5];
  double minutes;
};
extern const std::vector<ArmPose> kTable21Poses;

struct PokeSimulatorOptions {
  std::uint32_t seed = 1;
  double pokes_per_minute = 60;  // per pose, times the Table 2.1 duration
  int rest_samples = 40;         // per pose, no contact (for the tare)
  // The tip: force modulus uniform in [force_min, force_max], direction within tilt_max of the
  // inward normal, a small contact moment (a couple of about moment_arm x |f|).
  double force_min = 2.0, force_max = 8.0, tilt_max_deg = 35.0, moment_arm = 0.0007;
  // Capacitive response: gain x |f| x exp(-d^2 / (2 sigma^2)) counts, Gaussian noise, 8 bits;
  // a taxel is reported when >= threshold.
  double gain_per_newton = 40.0, sigma = 0.0022, taxel_noise = 1.5;
  int threshold = 10;
  // F/T sensor: white Gaussian noise and a constant offset per pose (uniform in ±offset per axis).
  // The noise is chosen so that single-dataset errors span the thesis's Fig. 2.6 range (about
  // 9-22 mm unconstrained): "noise comparable to iCub's".
  double force_noise = 0.3, torque_noise = 0.015, force_offset = 2.0, torque_offset = 0.1;
  double encoder_noise_deg = 0.1;     // recorded joint angles
  double double_contact_rate = 0.08;  // a second simultaneous poke, >= 25 mm away
  // The arm, required (the robot's stance file: sim::SkinArm): its F/T sensor (a frame: the cut,
  // or a frame welded to it), and the model joints that play Table 2.1's j0-j3 (shoulder pitch,
  // roll, yaw, elbow), each with the sign that takes the table's (iCub's) angles to the model's.
  std::string sensor_frame;
  std::array<std::string, 4> joints;
  std::array<double, 4> joint_signs = {1, 1, 1, 1};
};

// Throws EstimationError naming the first option outside its sane range (a NaN, a negative noise,
// more than kMaxPokesPerMinute pokes a minute: 7800 in Table 2.1's longest pose).
inline constexpr double kMaxPokesPerMinute = 600;
void check_options(const PokeSimulatorOptions& o);

// The truth behind one simulated event: the arm's true joints (PokeDataset::joints order), the
// pokes on the patch (skin frame: point on the cover, force on the robot, contact moment) and the
// wrench the F/T sensor truly feels (without its offset and noise). The HIL bench plays these
// through the boards (skinwbc-poke-sim).
struct PokeContact {
  Vector3 c, f, mu;
};
struct PokeTruth {
  int dataset = 0;
  std::vector<double> q;
  std::vector<PokeContact> pokes;  // none: a rest sample
  Vector6 wrench = Vector6::Zero();
};

// Generates the 7 datasets of Table 2.1 on `patch` (true taxel positions), with the F/T wrench from
// the model's RNEA (the sub-chain's weight included, as a sensor sees it); and, given `truth`,
// each event's truth (the same random draws either way).
PokeDataset simulate_pokes(const model::Model& m, const SkinPatch& patch, const PokeSimulatorOptions& o = {},
                           std::vector<PokeTruth>* truth = nullptr);

}  // namespace skinwbc::estimation
