// SPDX-License-Identifier: BSD-3-Clause
#include "perch/modal/record.hpp"

#include "input_file.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace perch::modal {

namespace {

// Location and setup numbers are small integers; this bounds them well inside int.
constexpr double kMaxId = 1e6;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Splits on sep without a stringstream (a 10-minute record has 60000 rows).
std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t end = s.find(sep, start);
    out.push_back(
        trim(s.substr(start, end == std::string::npos ? std::string::npos : end - start)));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

bool to_double(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(*v);
}

// "name=s1 location=1 pos_along_beam_m=0.45" -> SensorInfo.
bool parse_sensor(const std::string& text, SensorInfo* info, std::string* why) {
  std::stringstream ss(text);
  std::string field;
  bool has_name = false, has_loc = false, has_pos = false;
  while (ss >> field) {
    const auto eq = field.find('=');
    if (eq == std::string::npos) {
      *why = "sensor field \"" + field + "\" is not key=value";
      return false;
    }
    const std::string key = field.substr(0, eq), value = field.substr(eq + 1);
    double v = 0.0;
    if (key == "name") {
      info->name = value;
      has_name = !value.empty();
    } else if (key == "location") {
      if (!to_double(value, &v) || v < 1 || v > kMaxId || v != std::floor(v)) {
        *why = "sensor location \"" + value + "\" is not an integer in [1, 1000000]";
        return false;
      }
      info->location = static_cast<int>(v);
      has_loc = true;
    } else if (key == "pos_along_beam_m") {
      if (!to_double(value, &v)) {
        *why = "sensor pos_along_beam_m \"" + value + "\" is not a number";
        return false;
      }
      info->pos_along_beam_m = v;
      has_pos = true;
    }
  }
  if (!has_name || !has_loc || !has_pos) {
    *why = "sensor line needs name=, location= and pos_along_beam_m=";
    return false;
  }
  return true;
}

}  // namespace

Result<Record> parse_record(std::istream& in, const std::string& source) {
  Record rec;
  rec.source = source;
  int line_no = 0;
  auto fail = [&](const std::string& why) {
    return make_error(source + ":" + std::to_string(line_no) + ": " + why);
  };
  std::string line;
  bool have_format = false, have_columns = false;
  double header_rate_hz = 0.0;
  std::vector<double> time_s;
  std::vector<double> values;
  size_t n_channels = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (!have_format) {
      if (t != "# perch-beam-record v1")
        return fail("first line must be \"# perch-beam-record v1\"");
      have_format = true;
      continue;
    }
    if (t.empty()) continue;
    if (t[0] == '#') {
      if (have_columns) return fail("header line after the column header");
      const std::string body = trim(t.substr(1));
      const auto colon = body.find(':');
      if (colon == std::string::npos) continue;  // comment
      const std::string key = trim(body.substr(0, colon)), value = trim(body.substr(colon + 1));
      double v = 0.0;
      if (key == "setup") {
        if (!to_double(value, &v) || v != std::floor(v) || std::fabs(v) > kMaxId)
          return fail("setup is not an integer in [-1000000, 1000000]");
        rec.setup = static_cast<int>(v);
      } else if (key == "sample_rate_hz") {
        if (!to_double(value, &v) || v <= 0.0)
          return fail("sample_rate_hz is not a positive number");
        header_rate_hz = v;
      } else if (key == "sensor") {
        SensorInfo info;
        std::string why;
        if (!parse_sensor(value, &info, &why)) return fail(why);
        rec.sensors.push_back(info);
      }
      continue;
    }
    const std::vector<std::string> cells = split(t, ',');
    if (!have_columns) {
      if (cells.empty() || cells[0] != "time_s")
        return fail("column header must start with time_s");
      if (cells.size() < 2) return fail("no data column");
      if (cells.size() - 1 != rec.sensors.size()) {
        return fail(std::to_string(cells.size() - 1) + " data columns but " +
                    std::to_string(rec.sensors.size()) + " \"# sensor:\" lines");
      }
      for (size_t c = 1; c < cells.size(); ++c) {
        const std::string expected = rec.sensors[c - 1].name + "_acc_mps2";
        if (cells[c] != expected) {
          return fail("column " + std::to_string(c + 1) + " is \"" + cells[c] + "\", expected \"" +
                      expected + "\" (sensor lines and columns must be in the same order)");
        }
      }
      n_channels = cells.size() - 1;
      have_columns = true;
      continue;
    }
    if (cells.size() != n_channels + 1) {
      return fail("row has " + std::to_string(cells.size()) + " columns, expected " +
                  std::to_string(n_channels + 1));
    }
    for (size_t c = 0; c < cells.size(); ++c) {
      double v = 0.0;
      if (!to_double(cells[c], &v)) {
        return fail("column " + std::to_string(c + 1) + ": \"" + cells[c] +
                    "\" is not a finite number");
      }
      if (c == 0) {
        time_s.push_back(v);
      } else {
        values.push_back(v);
      }
    }
    // Uniform time: the step is fixed by the header rate or by the first two rows.
    const size_t k = time_s.size();
    if (k >= 2) {
      const double step = header_rate_hz > 0.0 ? 1.0 / header_rate_hz : time_s[1] - time_s[0];
      if (!(step > 0.0)) return fail("time does not increase");
      const double d = time_s[k - 1] - time_s[k - 2];
      if (std::abs(d - step) > 0.01 * step) {
        std::ostringstream os;
        os << "non-uniform time: step " << d << " s, expected " << step << " s";
        return fail(os.str());
      }
    }
    rec.last_line = line_no;
  }
  if (!have_format) return fail("empty file");
  if (!have_columns) return fail("no column header (time_s,...)");
  if (time_s.size() < 2) return fail("fewer than 2 data rows");
  rec.sample_rate_hz = header_rate_hz > 0.0 ? header_rate_hz
                                            : static_cast<double>(time_s.size() - 1) /
                                                  (time_s.back() - time_s.front());
  const auto rows = static_cast<Eigen::Index>(time_s.size());
  const auto cols = static_cast<Eigen::Index>(n_channels);
  rec.acc_mps2 = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      values.data(), rows, cols);
  return rec;
}

Result<Record> load_record(const std::string& path) {
  std::ifstream in;
  if (auto e = open_input(path, kMaxRecordBytes, in)) return *e;
  return parse_record(in, path);
}

}  // namespace perch::modal
