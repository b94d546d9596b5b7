#include "sightline/ptz/head_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sightline::ptz {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double lerp(double a, double b, double t) {
  return a + (b - a) * t;
}

double speed_at(int code, int code_max, double min_deg_s, double max_deg_s) {
  if (code_max <= 1) return max_deg_s;
  const double t = std::clamp((code - 1.0) / (code_max - 1.0), 0.0, 1.0);
  return lerp(min_deg_s, max_deg_s, t);
}

}  // namespace

const char* head_protocol_name(HeadProtocol protocol) {
  return protocol == HeadProtocol::kVisca ? "visca" : "pelco-d";
}

const char* head_model_problem(const HeadModel& m) {
  if (m.pan_min_deg >= m.pan_max_deg) return "pan_min_deg must be below pan_max_deg";
  if (m.tilt_min_deg >= m.tilt_max_deg) return "tilt_min_deg must be below tilt_max_deg";
  if (m.pan_units_per_deg <= 0.0 || m.tilt_units_per_deg <= 0.0) {
    return "units per degree must be positive";
  }
  if (m.zoom_min > m.zoom_max) return "zoom_min must not exceed zoom_max";
  if (m.zoom_table_size < 2) return "zoom_fov table needs at least two points";
  for (std::size_t i = 1; i < m.zoom_table_size; ++i) {
    if (m.zoom_table[i].zoom <= m.zoom_table[i - 1].zoom) {
      return "zoom_fov table zoom positions must increase";
    }
    if (m.zoom_table[i].hfov_deg >= m.zoom_table[i - 1].hfov_deg) {
      return "zoom_fov table field of view must decrease as zoom increases";
    }
  }
  if (m.zoom_table[m.zoom_table_size - 1].hfov_deg <= 0.0) return "field of view must be > 0";
  if (m.image_aspect <= 0.0) return "image_aspect must be positive";
  if (m.pan_speed_max_deg_s <= 0.0 || m.tilt_speed_max_deg_s <= 0.0) {
    return "speeds must be positive";
  }
  return nullptr;
}

double hfov_deg_at_zoom(const HeadModel& m, double zoom) {
  const auto& t = m.zoom_table;
  const std::size_t n = m.zoom_table_size;
  if (n == 0) return 0.0;
  if (zoom <= t[0].zoom) return t[0].hfov_deg;
  for (std::size_t i = 1; i < n; ++i) {
    if (zoom <= t[i].zoom) {
      return lerp(t[i - 1].hfov_deg, t[i].hfov_deg,
                  (zoom - t[i - 1].zoom) / (t[i].zoom - t[i - 1].zoom));
    }
  }
  return t[n - 1].hfov_deg;
}

double zoom_for_hfov_deg(const HeadModel& m, double hfov_deg) {
  const auto& t = m.zoom_table;
  const std::size_t n = m.zoom_table_size;
  if (n == 0) return m.zoom_min;
  double zoom = t[n - 1].zoom;
  if (hfov_deg >= t[0].hfov_deg) {
    zoom = t[0].zoom;
  } else {
    for (std::size_t i = 1; i < n; ++i) {
      if (hfov_deg >= t[i].hfov_deg) {
        zoom = lerp(t[i - 1].zoom, t[i].zoom,
                    (t[i - 1].hfov_deg - hfov_deg) / (t[i - 1].hfov_deg - t[i].hfov_deg));
        break;
      }
    }
  }
  return std::clamp(zoom, m.zoom_min, m.zoom_max);
}

double vfov_deg_for_hfov(double hfov_deg, double aspect) {
  return 2.0 * std::atan(std::tan(hfov_deg / 2.0 / kDegPerRad) / aspect) * kDegPerRad;
}

std::int32_t pan_deg_to_units(const HeadModel& m, double pan_deg) {
  const double sign = m.pan_units_right ? -1.0 : 1.0;
  return static_cast<std::int32_t>(std::lround(sign * pan_deg * m.pan_units_per_deg));
}

double pan_units_to_deg(const HeadModel& m, std::int32_t units) {
  const double sign = m.pan_units_right ? -1.0 : 1.0;
  return sign * units / m.pan_units_per_deg;
}

std::int32_t tilt_deg_to_units(const HeadModel& m, double tilt_deg) {
  return static_cast<std::int32_t>(std::lround(tilt_deg * m.tilt_units_per_deg));
}

double tilt_units_to_deg(const HeadModel& m, std::int32_t units) {
  return units / m.tilt_units_per_deg;
}

double pan_speed_deg_s(const HeadModel& m, int code) {
  return speed_at(code, m.speed_code_max, m.pan_speed_min_deg_s, m.pan_speed_max_deg_s);
}

double tilt_speed_deg_s(const HeadModel& m, int code) {
  return speed_at(code, m.speed_code_max, m.tilt_speed_min_deg_s, m.tilt_speed_max_deg_s);
}

}  // namespace sightline::ptz
