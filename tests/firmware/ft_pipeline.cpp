// The F/T app's pipeline on a deterministic stimulus: a random calibration matrix, tare, filter,
// rails, raw and calibrated modes. Prints every frame and, on QEMU, the instructions per sample.
#include "ft/ft_app.hpp"
#include "pipeline_util.hpp"

using namespace skinwbc;

int test_main() {
  fw::FtConfig cfg;
  for (auto& row : cfg.matrix)
    for (auto& c : row) c = static_cast<std::int16_t>(static_cast<std::int32_t>(pipeline::next() % 65536u) - 32768);
  cfg.filter_alpha = 8000;
  cfg.mode = proto::TxMode::both;
  fw::FtApp app({7, 1, 1, 0, 0, 4}, cfg);
  fw::FtApp::Out out;
  std::uint16_t raw[6];
  std::uint32_t counts = 0, calls = 0;
  for (int k = 0; k < 1000; ++k) {
    for (int j = 0; j < 6; ++j) {
      const std::int32_t wave = static_cast<std::int32_t>((k * (j + 3)) % 4000) - 2000;
      raw[j] = static_cast<std::uint16_t>(32768 + wave * 8 + static_cast<std::int32_t>(pipeline::next() % 64));
    }
    if (k % 97 == 0) raw[k % 6] = 0xFFFF;  // a rail now and then
    if (k == 500) {
      const auto f = proto::encode(proto::FtTareNow{}, proto::kHostAddress, 4);
      app.on_frame(*f, out);
    }
    const std::uint32_t t0 = test_counter();
    app.process(raw, out);
    counts += test_counter() - t0;
    ++calls;
    proto::CanFrame f;
    while (out.pop(f)) pipeline::print_frame(f);
  }
  pipeline::print_cost("ft process (1 sample, mode both)", counts, calls);
  test_out(out.dropped() == 0 && out.invalid() == 0 ? "ft pipeline: ok\n" : "ft pipeline: FRAMES LOST\n");
  return out.dropped() == 0 && out.invalid() == 0 ? 0 : 1;
}
