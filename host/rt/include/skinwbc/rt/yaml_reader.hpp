// The one YAML reader of the controller's configuration and of the scenario files. Every error is
// an Error (the caller's type) reading `FILE:LINE: key: why` (the line left out when YAML has none).
// A map's keys are all known, none twice, the required ones present; values are checked as read.
#pragma once
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>

namespace skinwbc::rt {

template <class Error>
class YamlReader {
 public:
  // Relative file names are resolved against base_dir; with check_files, they must exist.
  explicit YamlReader(std::string origin, std::string base_dir = "", bool check_files = false)
      : origin_(std::move(origin)), base_(std::move(base_dir)), files_(check_files) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& why) const {
    const int line = n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
    throw Error(origin_ + (line ? ":" + std::to_string(line) : "") + ": " + key + ": " + why);
  }
  // A map's keys: each a plain name, once, known; the required ones present.
  template <class Names>
  void keys(const YAML::Node& n, const std::string& where, const Names& known, std::initializer_list<const char*> required = {}) const {
    if (!n.IsMap()) fail(n, where, "expected a map");
    std::set<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) fail(kv.first, where.empty() ? "(a key)" : where, "a key must be a plain name");
      const std::string k = kv.first.as<std::string>();
      if (!seen.insert(k).second) fail(kv.first, joined(where, k), "given twice (YAML would keep only one)");
      bool ok = false;
      for (const auto& c : known) ok = ok || k == c;
      if (!ok) fail(kv.first, joined(where, k), "unknown key");
    }
    for (const char* r : required)
      if (!n[r]) fail(n, joined(where, r), "missing");
  }
  void keys(const YAML::Node& n, const std::string& where, std::initializer_list<const char*> known,
            std::initializer_list<const char*> required = {}) const {
    keys<std::initializer_list<const char*>>(n, where, known, required);
  }
  // A scalar as it is (maybe empty), or one that must not be empty.
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n || !n.IsScalar()) fail(n, key, "expected a string");
    return n.as<std::string>();
  }
  std::string nonempty_text(const YAML::Node& n, const std::string& key) const {
    std::string s = text(n, key);
    if (s.empty()) fail(n, key, "must not be empty");
    return s;
  }
  // A finite number; and within [lo, hi]; and whole.
  double number(const YAML::Node& n, const std::string& key) const {
    if (!n || !n.IsScalar()) fail(n, key, "expected a number");
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(n, key, "not finite");
    return v;
  }
  double number(const YAML::Node& n, const std::string& key, double lo, double hi) const {
    const double v = number(n, key);
    if (v < lo || v > hi) {
      std::ostringstream s;
      s << "must be in [" << lo << ", " << hi << "], got " << n.Scalar();
      fail(n, key, s.str());
    }
    return v;
  }
  int integer(const YAML::Node& n, const std::string& key, int lo, int hi) const {
    const double v = number(n, key);
    if (v != std::floor(v)) fail(n, key, "expected a whole number, got " + n.Scalar());
    if (v < lo || v > hi) fail(n, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + n.Scalar());
    return static_cast<int>(v);
  }
  bool boolean(const YAML::Node& n, const std::string& key) const {
    if (!n || !n.IsScalar()) fail(n, key, "expected true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected true or false");
    }
  }
  // One of the named options.
  template <class E>
  E choice(const YAML::Node& n, const std::string& key, std::initializer_list<std::pair<const char*, E>> options) const {
    const std::string s = text(n, key);
    std::string all;
    for (const auto& [name, v] : options) {
      if (s == name) return v;
      all += (all.empty() ? "" : ", ") + std::string(name);
    }
    fail(n, key, "must be one of " + all + ", got '" + s + "'");
  }
  // A file name, resolved against the base directory (and there, with check_files).
  std::string file(const YAML::Node& n, const std::string& key) const {
    namespace fs = std::filesystem;
    const std::string s = nonempty_text(n, key);
    const fs::path p = fs::path(s).is_absolute() ? fs::path(s) : fs::path(base_) / s;
    if (files_ && !fs::exists(p)) fail(n, key, "no such file: " + p.string());
    return p.string();
  }
  // A map of known names to numbers (empty when n is absent).
  std::map<std::string, double> numbers(const YAML::Node& n, const std::string& where, const std::set<std::string>& known) const {
    std::map<std::string, double> out;
    if (!n) return out;
    keys(n, where, known);
    for (const auto& kv : n) out[kv.first.as<std::string>()] = number(kv.second, where + "." + kv.first.as<std::string>());
    return out;
  }
  const std::string& origin() const { return origin_; }

 private:
  static std::string joined(const std::string& where, const std::string& k) { return where.empty() ? k : where + "." + k; }
  std::string origin_, base_;
  bool files_;
};

}  // namespace skinwbc::rt
