// The configuration's reader and the section parsers split over config.cpp and config_control.cpp.
#pragma once
#include <string>

#include "skinwbc/rt/config.hpp"
#include "skinwbc/rt/yaml_reader.hpp"

namespace skinwbc::rt::config_detail {

using Parser = YamlReader<ConfigError>;
inline std::string at(const std::string& where, std::size_t i) { return where + "[" + std::to_string(i) + "]"; }

// control: (the solver, the posture, the tasks, the force law), control.floating, control.script.
void parse_control(const Parser& p, const YAML::Node& root, ControllerConfig& c);
void parse_floating(const Parser& p, const YAML::Node& root, ControllerConfig& c);
void parse_script(const Parser& p, const YAML::Node& root, ControllerConfig& c);

}  // namespace skinwbc::rt::config_detail
