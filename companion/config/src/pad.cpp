// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/pad.hpp"

#include <array>
#include <cmath>
#include <set>

#include "perch/util/yaml_reader.hpp"

namespace perch::companion {

TagFamilyInfo tag_family_info(const std::string& name) {
  if (name == "tag36h11") return {name, 587, 8, 10};
  if (name == "tag25h9") return {name, 35, 7, 9};
  if (name == "tag16h5") return {name, 30, 6, 8};
  return {"", 0, 0, 0};
}

const PadTag* PadLayout::find(int id) const {
  for (const auto& t : tags) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

double PadLayout::outer_side_m(const PadTag& tag) const {
  return tag.side_m * family.total_width / family.width_at_border;
}

Eigen::Vector3d tag_point_pad_m(const PadTag& tag, double u_m, double v_m) {
  const double c = std::cos(tag.yaw_rad);
  const double s = std::sin(tag.yaw_rad);
  const double x = -v_m;
  const double y = u_m;
  return {tag.centre_pad_m.x() + c * x - s * y, tag.centre_pad_m.y() + s * x + c * y, 0.0};
}

std::array<Eigen::Vector3d, 4> tag_corners_pad_m(const PadTag& tag, double side_m) {
  const double h = side_m / 2.0;
  return {tag_point_pad_m(tag, -h, h), tag_point_pad_m(tag, h, h), tag_point_pad_m(tag, h, -h),
          tag_point_pad_m(tag, -h, -h)};
}

namespace {

// Separating-axis test for two convex quadrilaterals (squares here): they
// overlap with positive area unless some edge normal separates them.
bool squares_overlap(const std::array<Eigen::Vector3d, 4>& a,
                     const std::array<Eigen::Vector3d, 4>& b) {
  constexpr double kTouch_m = 1e-9;  // shared edges are allowed
  for (const auto* poly : {&a, &b}) {
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d e = ((*poly)[(i + 1) % 4] - (*poly)[i]).head<2>();
      const Eigen::Vector2d n(-e.y(), e.x());
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (int k = 0; k < 4; ++k) {
        const double pa = n.dot(a[k].head<2>());
        const double pb = n.dot(b[k].head<2>());
        amin = std::min(amin, pa);
        amax = std::max(amax, pa);
        bmin = std::min(bmin, pb);
        bmax = std::max(bmax, pb);
      }
      const double tol = kTouch_m * n.norm();
      if (amax <= bmin + tol || bmax <= amin + tol) return false;
    }
  }
  return true;
}

std::string tag_name(const PadLayout& pad, std::size_t index) {
  return pad.source + ": tag " + std::to_string(index) + " (id " +
         std::to_string(pad.tags[index].id) + ")";
}

}  // namespace

Expected<PadLayout> validate_pad(PadLayout pad) {
  if (pad.family.name.empty()) return make_error(pad.source + ": unknown tag family");
  if (pad.tags.empty()) return make_error(pad.source + ": the pad has no tags");
  std::set<int> seen;
  for (std::size_t i = 0; i < pad.tags.size(); ++i) {
    const PadTag& t = pad.tags[i];
    if (t.id < 0 || t.id >= pad.family.code_count) {
      return make_error(tag_name(pad, i) + ": id out of range for " + pad.family.name + " (0.." +
                        std::to_string(pad.family.code_count - 1) + ")");
    }
    if (!seen.insert(t.id).second) return make_error(tag_name(pad, i) + ": duplicate id");
    if (!std::isfinite(t.side_m) || t.side_m <= 0.0) {
      return make_error(tag_name(pad, i) + ": side_m must be positive");
    }
    if (!t.centre_pad_m.allFinite() || !std::isfinite(t.yaw_rad)) {
      return make_error(tag_name(pad, i) + ": centre and yaw must be finite");
    }
  }
  for (std::size_t i = 0; i < pad.tags.size(); ++i) {
    for (std::size_t j = i + 1; j < pad.tags.size(); ++j) {
      const auto a = tag_corners_pad_m(pad.tags[i], pad.outer_side_m(pad.tags[i]));
      const auto b = tag_corners_pad_m(pad.tags[j], pad.outer_side_m(pad.tags[j]));
      if (squares_overlap(a, b)) {
        return make_error(tag_name(pad, j) + ": overlaps tag id " + std::to_string(pad.tags[i].id) +
                          " (their white borders included)");
      }
    }
  }
  return pad;
}

Expected<PadLayout> parse_pad(const std::string& yaml_text, const std::string& source) {
  util::YamlReader r(source);
  const auto loaded = r.load_text(yaml_text);
  if (!loaded) return make_error(r.message());
  const YAML::Node& root = *loaded;
  r.check_keys(root, "", {"name", "family", "tags"});
  PadLayout pad;
  pad.source = source;
  r.text(root, "", "name", pad.name, false);
  std::string family;
  if (r.text(root, "", "family", family, true)) {
    pad.family = tag_family_info(family);
    if (pad.family.name.empty())
      r.error(root["family"], "family",
              "unknown tag family '" + family + "' (tag36h11, tag25h9, tag16h5)");
  }
  YAML::Node tags;
  if (r.sequence(root, "", "tags", tags, true)) {
    if (tags.size() > 587) r.error(tags, "tags", "more tags than any family has ids");
    for (std::size_t i = 0; i < tags.size() && i <= 587; ++i) {
      const YAML::Node t = tags[i];
      const std::string at = "tags[" + std::to_string(i) + "]";
      if (!t.IsMap()) {
        r.error(t, at, "expected a mapping {id, side_m, centre_m[, yaw_deg]}");
        continue;
      }
      r.check_keys(t, at, {"id", "side_m", "centre_m", "yaw_deg"});
      PadTag tag;
      double yaw_deg = 0.0;
      std::array<double, 2> centre{};
      // Physical bounds: a printed tag is at most 10 m across and within
      // 100 m of the landing point.
      const bool ok = r.integer(t, at, "id", tag.id, true, util::within(0, 586)) &
                      r.real(t, at, "side_m", tag.side_m, true, util::above(0.0, 10.0, "m")) &
                      r.vector(t, at, "centre_m", centre, true, util::within(-100.0, 100.0, "m"));
      if (t["yaw_deg"]) r.real(t, at, "yaw_deg", yaw_deg, false, util::within(-360, 360, "deg"));
      if (!ok) continue;
      tag.centre_pad_m = {centre[0], centre[1]};
      tag.yaw_rad = yaw_deg * M_PI / 180.0;
      pad.tags.push_back(tag);
    }
  }
  if (!r.ok()) return make_error(r.message());
  return validate_pad(std::move(pad));
}

Expected<PadLayout> load_pad(const std::string& path) {
  auto text = util::read_text_file(path, util::kMaxYamlBytes);
  if (!text) return make_error(text.error());
  return parse_pad(*text, path);
}

std::string default_pad_path() {
  return std::string(PERCH_COMPANION_DATA_DIR) + "/pad_default.yaml";
}

}  // namespace perch::companion
