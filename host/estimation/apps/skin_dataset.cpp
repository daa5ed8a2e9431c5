// skinwbc-skin-dataset: simulates poking the generated forearm skin patch in the 7 arm poses of
// Table 2.1 (§2.3) and writes the recording, the true taxel file and the patch's mesh.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>

#include "skinwbc/estimation/poke_dataset.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;

int main(int argc, char** argv) {
  CLI::App app{"Simulate poking the forearm skin (7 poses of Table 2.1) and write the dataset for skinwbc-calibrate."};
  std::string out, reference, mesh_out, urdf = std::string(SKINWBC_ROBOTS_DIR) + "/humanoid23.urdf";
  estimation::PokeSimulatorOptions o;
  app.add_option("-o,--output", out, "the poke dataset to write")->required();
  app.add_option("--reference", reference, "also write the true taxel positions (taxel file)");
  app.add_option("--mesh", mesh_out, "also write the patch's surface mesh (one triangle a line: 9 numbers)");
  app.add_option("--urdf", urdf, "robot model")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--seed", o.seed)->capture_default_str();
  app.add_option("--pokes-per-minute", o.pokes_per_minute, "per pose, times its Table 2.1 duration")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--force-noise", o.force_noise, "F/T force noise, N (std)")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--torque-noise", o.torque_noise, "F/T torque noise, N m (std)")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--double-contacts", o.double_contact_rate, "share of events with a second poke")->capture_default_str()->check(CLI::Range(0.0, 1.0));
  CLI11_PARSE(app, argc, argv);
  try {
    const model::Model m = model::model_from_urdf_file(urdf);
    const estimation::SkinPatch patch = estimation::make_forearm_patch();
    std::fprintf(stderr, "simulating %zu poses on %zu taxels ...\n", estimation::kTable21Poses.size(), patch.taxels.size());
    const estimation::PokeDataset d = estimation::simulate_pokes(m, patch, o);
    estimation::write_dataset_file(out, d);
    if (!reference.empty()) estimation::write_taxel_file(reference, patch.taxels);
    if (!mesh_out.empty()) estimation::write_mesh_file(mesh_out, patch.mesh);
    std::fprintf(stderr, "wrote %zu events (%d datasets) to %s\n", d.events.size(), d.datasets(), out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-skin-dataset: %s\n", e.what());
    return 1;
  }
  return 0;
}
