// skinwbc-skin-dataset: simulates poking a skin patch (the generated forearm, or a taxel file and
// its cover's mesh) in the 7 arm poses of Table 2.1 (§2.3) and writes the recording, the true
// taxel file and the patch's mesh. The arm (its F/T sensor, Table 2.1's joints, the patch's frame)
// comes from the robot's stance file (ROBOT.stance.yaml: forearm) where the flags do not name it.
#include "skinwbc/cli.hpp"
#include "skinwbc/data_dir.hpp"
#include <cstdio>
#include <fstream>

#include "skinwbc/estimation/poke_dataset.hpp"
#include "skinwbc/estimation/skin_files.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/sim/stance.hpp"

using namespace skinwbc;

int main(int argc, char** argv) {
  CLI::App app{"Simulate poking the forearm skin (7 poses of Table 2.1) and write the dataset for skinwbc-calibrate."};
  std::string out, reference, mesh_out, taxels_in, cover_in, frame, urdf = cli::data_dir("robots") + "/humanoid23.urdf";
  estimation::PokeSimulatorOptions o;
  app.add_option("-o,--output", out, "the poke dataset to write")->required();
  app.add_option("--reference", reference, "also write the true taxel positions (taxel file)");
  app.add_option("--mesh", mesh_out, "also write the patch's surface mesh (one triangle a line: 9 numbers)");
  app.add_option("--taxels", taxels_in, "the patch: a taxel file (ours or iCub's) instead of the generated forearm")->check(CLI::ExistingFile);
  app.add_option("--cover", cover_in, "the patch's cover: a mesh file (without it, each taxel's tangent plane)")
      ->check(CLI::ExistingFile)
      ->needs("--taxels");
  app.add_option("--frame", frame, "the patch's model frame (--taxels' coordinates; default: the stance file's forearm.frame)");
  app.add_option("--urdf", urdf, "robot model")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--seed", o.seed)->capture_default_str();
  app.add_option("--pokes-per-minute", o.pokes_per_minute, "per pose, times its Table 2.1 duration")
      ->capture_default_str()
      ->check(skinwbc::cli::positive);
  app.add_option("--force-noise", o.force_noise, "F/T force noise, N (std)")->capture_default_str()->check(skinwbc::cli::non_negative);
  app.add_option("--torque-noise", o.torque_noise, "F/T torque noise, N m (std)")->capture_default_str()->check(skinwbc::cli::non_negative);
  app.add_option("--double-contacts", o.double_contact_rate, "share of events with a second poke")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--sensor", o.sensor_frame, "the arm's F/T sensor: its frame (the cut, or a frame welded to it; default: forearm.ft)");
  std::vector<std::string> joints;
  std::vector<double> signs;
  app.add_option("--joints", joints, "the model's joints for Table 2.1's j0-j3 (shoulder pitch, roll, yaw, elbow; default: forearm.poke_joints)")
      ->expected(4);
  app.add_option("--signs", signs, "their signs, 1 or -1: Table 2.1's angles to the model's (default: forearm.poke_signs, or 1 1 1 1 with --joints)")
      ->expected(4);
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;
  try {
    if (frame.empty() || o.sensor_frame.empty() || joints.empty()) {                             // the rest from the robot's stance file
      const sim::SkinArm a = sim::skin_arm_for(urdf, "or give --frame, --sensor and --joints");  // ROBOT.stance.yaml
      if (frame.empty()) frame = a.frame;
      if (o.sensor_frame.empty()) o.sensor_frame = a.ft;
      if (joints.empty()) o.joints = a.poke_joints, o.joint_signs = a.poke_signs;
    }
    for (std::size_t k = 0; k < joints.size(); ++k) o.joints[k] = joints[k];
    for (std::size_t k = 0; k < signs.size(); ++k) o.joint_signs[k] = signs[k];
    const model::Model m = model::model_from_urdf_file(urdf);
    estimation::SkinPatch patch;
    if (taxels_in.empty()) {
      patch = estimation::make_forearm_patch(frame);
    } else {
      std::vector<std::string> warnings;
      patch = estimation::read_skin_patch(taxels_in, cover_in, frame, &warnings);
      for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
      m.frame_id(frame);  // throws for a frame the model lacks
    }
    std::fprintf(stderr, "simulating %zu poses on %zu taxels ...\n", estimation::kTable21Poses.size(), patch.taxels.size());
    const estimation::PokeDataset d = estimation::simulate_pokes(m, patch, o);
    estimation::write_dataset_file(out, d);
    if (!reference.empty()) {  // iCub's format, with the input's header when it has one
      estimation::SkinPositions p;
      if (!taxels_in.empty()) p = estimation::read_skin_positions(taxels_in);
      if (p.name.empty()) p.name = frame;
      p.taxels = patch.taxels;
      estimation::write_skin_positions_file(reference, p);
    }
    if (!mesh_out.empty()) estimation::write_mesh_file(mesh_out, patch.mesh);
    std::fprintf(stderr, "wrote %zu events (%d datasets) to %s\n", d.events.size(), d.datasets(), out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-skin-dataset: %s\n", e.what());
    return 1;
  }
  return 0;
}
