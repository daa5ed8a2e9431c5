// The skin app's whole pipeline on a deterministic stimulus: 16 triangles, baseline, presses,
// drift, a disconnected triangle, both modes. Prints every frame (host and QEMU must agree) and,
// on QEMU, the instructions per 16-triangle sample.
#include "pipeline_util.hpp"
#include "skin/skin_app.hpp"

using namespace skinwbc;

namespace {
fw::SkinApp::Readings g_r;
fw::SkinApp::Out g_out;

void stimulus(int k) {
  for (std::size_t t = 0; t < 16; ++t) {
    g_r[t].connected = t != 13;
    g_r[t].acked = true;
    for (std::size_t i = 0; i < 12; ++i) {
      const std::uint32_t noise = pipeline::next() % 9;
      std::uint32_t v = 18000u + static_cast<std::uint32_t>(t * 100 + i * 7) + noise + static_cast<std::uint32_t>(k / 20);
      // a press that moves across the triangles
      if (k > 40 && (static_cast<std::size_t>(k / 10) % 16) == t && i < 6) v += 900u + static_cast<std::uint32_t>(i) * 50u;
      if (t == 5 && i == 11 && k > 100) v = 0xFFFF;
      g_r[t].raw[i] = static_cast<std::uint16_t>(v);
    }
  }
}

void drain() {
  proto::CanFrame f;
  while (g_out.pop(f)) pipeline::print_frame(f);
}
}  // namespace

int test_main() {
  fw::SkinConfig cfg;
  cfg.enable_mask = 0xFFFF;
  cfg.thermal_pad_taxel = 0xFF;
  fw::SkinApp app({42, 1, 1, 0, 0, 3}, cfg);
  for (int k = 0; k < fw::SkinApp::kBaselineSamples; ++k) {
    stimulus(0);
    app.add_baseline_sample(g_r);
  }
  std::uint32_t counts = 0, calls = 0;
  for (int k = 0; k < 200; ++k) {
    stimulus(k);
    if (k == 150) {  // switch to the fast mode by command
      const auto f = proto::encode(proto::SetTxMode{{proto::TxMode::average_or_raw, 2000}}, proto::kHostAddress, 3);
      app.on_frame(*f, g_out);
    }
    const std::uint32_t t0 = test_counter();
    app.process(g_r, g_out);
    counts += test_counter() - t0;
    ++calls;
    drain();
  }
  pipeline::print_cost("skin process (16 triangles)", counts, calls);
  test_out(g_out.dropped() == 0 && g_out.invalid() == 0 ? "skin pipeline: ok\n" : "skin pipeline: FRAMES LOST\n");
  return g_out.dropped() == 0 && g_out.invalid() == 0 ? 0 : 1;
}
