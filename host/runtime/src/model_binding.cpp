#include "skinwbc/runtime/model_binding.hpp"

#include "skinwbc/estimation/skin_files.hpp"
#include "skinwbc/model/algorithms.hpp"

namespace skinwbc::runtime {

void bind_to_model(rt::ControllerConfig& c, const model::Model& m) {
  for (std::size_t i = 0; i < c.ft_sensors.size(); ++i) {
    rt::FtSensorConfig& f = c.ft_sensors[i];
    const std::string w = c.path + ": ft_sensors[" + std::to_string(i) + "] '" + f.name + "': ";
    try {
      if (!f.sensor.empty()) f.frame = m.frames[static_cast<std::size_t>(m.ft_sensor(f.sensor).frame)].name;
      model::require_transmitted_wrench(m, m.frame_id(f.frame));
    } catch (const model::ModelError& e) {
      throw rt::ConfigError(w + e.what());
    }
  }
  for (std::size_t i = 0; i < c.skin.size(); ++i) {
    rt::SkinPatchConfig& s = c.skin[i];
    const std::string w = c.path + ": skin[" + std::to_string(i) + "] '" + s.name + "': ";
    if (!s.layout.empty() && s.addresses.empty()) {
      estimation::SkinGuiLayout l;
      try {
        l = estimation::read_skingui_layout(s.layout);
      } catch (const estimation::EstimationError& e) {
        throw rt::ConfigError(w + e.what());
      }
      const rt::BusConfig* bus = nullptr;
      for (const auto& b : c.buses)
        if (b.interface == s.bus) bus = &b;
      if (!bus) throw rt::ConfigError(w + "no bus '" + s.bus + "'");
      for (const int a : l.boards) {
        bool skin_board = false;
        for (const auto& b : bus->boards) skin_board = skin_board || (b.address == a && b.kind == proto::BoardType::skin);
        if (!skin_board)
          throw rt::ConfigError(w + s.layout + " reads the patch with board " + std::to_string(a) + " (cardid), which bus " + s.bus +
                                " does not have as a skin board");
        s.addresses.push_back(static_cast<std::uint8_t>(a));
      }
    }
    try {
      m.frame_id(s.frame);
    } catch (const model::ModelError& e) {
      throw rt::ConfigError(w + e.what());
    }
  }
}

bool bound(const rt::ControllerConfig& c) {
  for (const auto& f : c.ft_sensors)
    if (f.frame.empty()) return false;
  for (const auto& s : c.skin)
    if (s.addresses.empty()) return false;
  return true;
}

}  // namespace skinwbc::runtime
