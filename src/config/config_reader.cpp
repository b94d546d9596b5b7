#include "sightline/config/config_reader.hpp"

#include <cmath>
#include <sstream>

namespace sightline::config {
namespace {

std::string line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? std::to_string(mark.line + 1) : "?";
}

}  // namespace

Section::Section(YAML::Node node, std::string path, std::string file)
    : node_(std::move(node)),
      path_(std::move(path)),
      file_(std::move(file)),
      read_keys_(std::make_shared<std::set<std::string>>()) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(where() + ": must be a mapping of keys to values");
  }
}

Section Section::load_file(const std::string& file) {
  try {
    return Section(YAML::LoadFile(file), "", file);
  } catch (const YAML::BadFile&) {
    throw ConfigError(file +
                      ": cannot open the configuration file; pass --config with a "
                      "readable YAML file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

Section Section::load_string(const std::string& text, const std::string& name) {
  try {
    return Section(YAML::Load(text), "", name);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

std::string Section::full_key(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  if (key.empty()) return path_;
  return path_ + "." + std::string(key);
}

std::string Section::where(std::string_view key) const {
  std::string line = "?";
  if (node_ && node_.IsMap() && !key.empty() && node_[std::string(key)]) {
    line = line_of(node_[std::string(key)]);
  } else if (node_) {
    line = line_of(node_);
  }
  const std::string name = full_key(key);
  return file_ + ":" + line + (name.empty() ? "" : ": " + name);
}

void Section::fail(std::string_view key, const std::string& problem) const {
  throw ConfigError(where(key) + ": " + problem);
}

bool Section::has(std::string_view key) const {
  return node_ && node_.IsMap() && node_[std::string(key)];
}

std::optional<YAML::Node> Section::value(std::string_view key) {
  read_keys_->insert(std::string(key));
  if (!has(key)) return std::nullopt;
  return node_[std::string(key)];
}

double Section::number(std::string_view key, double fallback, double min, double max) {
  const std::optional<YAML::Node> found = value(key);
  if (!found) return fallback;
  const YAML::Node& v = *found;
  double d = 0.0;
  if (!v.IsScalar() || !YAML::convert<double>::decode(v, d) || !std::isfinite(d)) {
    fail(key, "must be a number in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  if (d < min || d > max) {
    std::ostringstream s;
    s << "value " << d << " is out of range; allowed: " << min << " to " << max;
    fail(key, s.str());
  }
  return d;
}

std::int64_t Section::integer(std::string_view key, std::int64_t fallback, std::int64_t min,
                              std::int64_t max) {
  const std::optional<YAML::Node> found = value(key);
  if (!found) return fallback;
  const YAML::Node& v = *found;
  std::int64_t i = 0;
  if (!v.IsScalar() || !YAML::convert<std::int64_t>::decode(v, i)) {
    fail(key, "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  if (i < min || i > max) {
    fail(key, "value " + std::to_string(i) + " is out of range; allowed: " + std::to_string(min) +
                  " to " + std::to_string(max));
  }
  return i;
}

bool Section::flag(std::string_view key, bool fallback) {
  const std::optional<YAML::Node> found = value(key);
  if (!found) return fallback;
  const YAML::Node& v = *found;
  bool b = false;
  if (!v.IsScalar() || !YAML::convert<bool>::decode(v, b)) fail(key, "must be true or false");
  return b;
}

std::string Section::text(std::string_view key, const std::string& fallback) {
  const std::optional<YAML::Node> found = value(key);
  if (!found) return fallback;
  const YAML::Node& v = *found;
  if (!v.IsScalar()) fail(key, "must be a string");
  return v.Scalar();
}

std::string Section::choice(std::string_view key, const std::string& fallback,
                            const std::vector<std::string>& allowed) {
  const std::string s = text(key, fallback);
  for (const std::string& a : allowed) {
    if (s == a) return s;
  }
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "'" + s + "' is not allowed; allowed: " + list);
}

std::vector<double> Section::numbers(std::string_view key, const std::vector<double>& fallback,
                                     double min, double max, std::size_t size) {
  const std::optional<YAML::Node> found = value(key);
  if (!found) return fallback;
  const YAML::Node& v = *found;
  if (!v.IsSequence()) fail(key, "must be a list of numbers");
  if (size != 0 && v.size() != size) {
    fail(key,
         "must hold exactly " + std::to_string(size) + " numbers, has " + std::to_string(v.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    double d = 0.0;
    if (!v[i].IsScalar() || !YAML::convert<double>::decode(v[i], d) || d < min || d > max) {
      throw ConfigError(file_ + ":" + line_of(v[i]) + ": " + full_key(key) + "[" +
                        std::to_string(i) + "]: must be a number in [" + std::to_string(min) +
                        ", " + std::to_string(max) + "]");
    }
    out.push_back(d);
  }
  return out;
}

Section Section::child(std::string_view key) {
  const std::optional<YAML::Node> v = value(key);
  return Section(v ? *v : YAML::Node(YAML::NodeType::Null), full_key(key), file_);
}

void Section::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (read_keys_->count(key) == 0) {
      throw ConfigError(file_ + ":" + line_of(entry.first) + ": " + full_key(key) +
                        ": unknown key; check its spelling against config/sightline.yaml");
    }
  }
}

}  // namespace sightline::config
