// SPDX-License-Identifier: BSD-3-Clause
#include "perch/modal/planner.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "input_file.hpp"

namespace perch::modal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Prior normalised per mode to unit max magnitude over the candidates.
Eigen::MatrixXd normalised(const Eigen::MatrixXd& prior) {
  Eigen::MatrixXd p = prior;
  for (Eigen::Index m = 0; m < p.cols(); ++m) {
    const double big = p.col(m).cwiseAbs().maxCoeff();
    if (big > 0.0) p.col(m) /= big;
  }
  return p;
}

Result<std::map<int, Eigen::Index>> index_pads(const PlanRequest& r) {
  const auto n = static_cast<Eigen::Index>(r.pads.size());
  if (n == 0) return make_error("no candidate pad");
  if (static_cast<Eigen::Index>(r.pos_m.size()) != n) {
    return make_error("pos_m has " + std::to_string(r.pos_m.size()) + " entries for " +
                      std::to_string(n) + " pads");
  }
  if (r.prior.rows() != n) {
    return make_error("prior has " + std::to_string(r.prior.rows()) + " rows for " +
                      std::to_string(n) + " pads");
  }
  if (r.prior.cols() != static_cast<Eigen::Index>(r.modes.size()) || r.modes.empty()) {
    return make_error("prior has " + std::to_string(r.prior.cols()) + " columns for " +
                      std::to_string(r.modes.size()) + " target modes");
  }
  if (!r.prior.allFinite()) return make_error("prior has a non-finite amplitude");
  if (r.sensors < 2) return make_error("sensors " + std::to_string(r.sensors) + ": at least 2");
  if (!(r.entry_sigma > 0.0) || !std::isfinite(r.entry_sigma)) {
    return make_error("entry_sigma must be > 0");
  }
  if (!(r.z_min > 0.0) || !std::isfinite(r.z_min)) return make_error("z_min must be > 0");
  std::map<int, Eigen::Index> index;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(r.pos_m[static_cast<size_t>(i)])) {
      return make_error("pad " + std::to_string(r.pads[static_cast<size_t>(i)]) +
                        ": position not finite");
    }
    if (!index.emplace(r.pads[static_cast<size_t>(i)], i).second) {
      return make_error("pad " + std::to_string(r.pads[static_cast<size_t>(i)]) + " listed twice");
    }
  }
  for (Eigen::Index m = 0; m < r.prior.cols(); ++m) {
    if (!(r.prior.col(m).cwiseAbs().maxCoeff() > 0.0)) {
      return make_error("mode " + std::to_string(r.modes[static_cast<size_t>(m)]) +
                        ": prior is zero at every pad");
    }
  }
  return index;
}

// The chain forecast (planner.hpp) of a layout whose pads are all known to `index`.
std::vector<ModeForecast> forecast(const PlanRequest& r, const Eigen::MatrixXd& phi,
                                   const std::map<int, Eigen::Index>& index,
                                   const std::vector<std::vector<int>>& setups) {
  const double s2 = r.entry_sigma * r.entry_sigma;
  std::vector<ModeForecast> out;
  for (Eigen::Index m = 0; m < phi.cols(); ++m) {
    ModeForecast f;
    f.mode = r.modes[static_cast<size_t>(m)];
    f.reference_strength = kInf;
    f.sign_margin = kInf;
    std::map<int, double> var;  // placed pad -> variance of its global entry
    for (size_t k = 0; k < setups.size(); ++k) {
      if (k == 0) {
        for (int pad : setups[k])
          var[pad] = s2;
        continue;
      }
      double d = 0.0, var_n = 0.0;
      for (int pad : setups[k]) {
        const auto it = var.find(pad);
        if (it == var.end()) continue;
        const double p = phi(index.at(pad), m);
        d += p * p;
        var_n += p * p * (s2 + it->second);
      }
      f.reference_strength = std::min(f.reference_strength, std::sqrt(d));
      const double z = var_n > 0.0 ? d / std::sqrt(var_n) : 0.0;
      f.sign_margin = std::min(f.sign_margin, z);
      const double var_scale = d > 0.0 ? var_n / (d * d) : kInf;
      for (int pad : setups[k]) {
        if (var.count(pad) != 0) continue;
        const double p = phi(index.at(pad), m);
        var[pad] = p == 0.0 ? s2 : s2 + p * p * var_scale;
      }
    }
    double worst = 0.0;
    for (const auto& [pad, v] : var)
      worst = std::max(worst, v);
    f.max_entry_stderr = std::sqrt(worst);
    if (setups.size() < 2) f.reference_strength = f.sign_margin = 0.0;
    f.identifiable = setups.size() < 2 || f.sign_margin >= r.z_min;
    out.push_back(f);
  }
  return out;
}

struct Candidate {
  std::vector<int> references;
  std::vector<std::vector<int>> setups;  // new setups
  int relocations = 0;
  std::vector<ModeForecast> modes;
  double score = 0.0;
  double min_margin = 0.0;
  bool identifiable = false;
};

// Lexicographic: every mode identifiable, fewest setups, fewest relocations, best score,
// largest sign margin.
bool better(const Candidate& a, const Candidate& b) {
  if (a.identifiable != b.identifiable) return a.identifiable;
  if (a.setups.size() != b.setups.size()) return a.setups.size() < b.setups.size();
  if (a.relocations != b.relocations) return a.relocations < b.relocations;
  if (std::abs(a.score - b.score) > 1e-12) return a.score < b.score;
  return a.min_margin > b.min_margin + 1e-12;
}

void for_each_subset(const std::vector<int>& from, int size, long* budget,
                     const std::function<void(const std::vector<int>&)>& visit) {
  std::vector<int> pick(static_cast<size_t>(size));
  std::vector<size_t> idx(static_cast<size_t>(size));
  std::iota(idx.begin(), idx.end(), 0);
  if (static_cast<size_t>(size) > from.size()) return;
  while (*budget > 0) {
    for (size_t i = 0; i < idx.size(); ++i)
      pick[i] = from[idx[i]];
    visit(pick);
    --*budget;
    int i = size - 1;
    while (i >= 0 && idx[static_cast<size_t>(i)] ==
                         from.size() - static_cast<size_t>(size) + static_cast<size_t>(i)) {
      --i;
    }
    if (i < 0) return;
    ++idx[static_cast<size_t>(i)];
    for (size_t j = static_cast<size_t>(i) + 1; j < idx.size(); ++j)
      idx[j] = idx[j - 1] + 1;
  }
}

}  // namespace

Eigen::MatrixXd beam_prior(const BeamTheory& beam, const std::vector<double>& pos_m,
                           const std::vector<int>& modes) {
  Eigen::MatrixXd p(static_cast<Eigen::Index>(pos_m.size()),
                    static_cast<Eigen::Index>(modes.size()));
  for (size_t i = 0; i < pos_m.size(); ++i) {
    for (size_t m = 0; m < modes.size(); ++m) {
      p(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(m)) =
          beam.shape(modes[m], pos_m[i]);
    }
  }
  return p;
}

Result<std::vector<ModeForecast>> forecast_layout(const PlanRequest& request,
                                                  const std::vector<std::vector<int>>& setups) {
  const Result<std::map<int, Eigen::Index>> index = index_pads(request);
  if (!index.ok()) return index.error_detail();
  for (size_t k = 0; k < setups.size(); ++k) {
    for (int pad : setups[k]) {
      if (index.value().count(pad) == 0) {
        return make_error("setup " + std::to_string(k + 1) + ": pad " + std::to_string(pad) +
                          " is not a candidate");
      }
    }
  }
  return forecast(request, normalised(request.prior), index.value(), setups);
}

Result<LayoutPlan> plan_layout(const PlanRequest& r) {
  const Result<std::map<int, Eigen::Index>> indexed = index_pads(r);
  if (!indexed.ok()) return indexed.error_detail();
  const std::map<int, Eigen::Index>& index = indexed.value();
  const Eigen::MatrixXd phi = normalised(r.prior);

  std::set<int> measured;
  for (size_t k = 0; k < r.already.size(); ++k) {
    if (static_cast<int>(r.already[k].size()) > r.sensors) {
      return make_error("already-measured setup " + std::to_string(k + 1) + " has more pads than " +
                        std::to_string(r.sensors) + " sensors");
    }
    for (int pad : r.already[k]) {
      if (index.count(pad) == 0) {
        return make_error("already-measured setup " + std::to_string(k + 1) + ": pad " +
                          std::to_string(pad) + " is not a candidate");
      }
      measured.insert(pad);
    }
  }
  // The pads still to measure, in order along the structure.
  std::vector<int> remaining;
  for (int pad : r.pads) {
    if (measured.count(pad) == 0) remaining.push_back(pad);
  }
  std::stable_sort(remaining.begin(), remaining.end(), [&](int a, int b) {
    return r.pos_m[static_cast<size_t>(index.at(a))] < r.pos_m[static_cast<size_t>(index.at(b))];
  });
  const std::vector<int> eligible =
      r.already.empty() ? r.pads : std::vector<int>(measured.begin(), measured.end());
  const std::set<int> last(r.already.empty()
                               ? std::set<int>{}
                               : std::set<int>(r.already.back().begin(), r.already.back().end()));

  Candidate best;
  bool have = false;
  long budget = r.max_candidate_sets;
  for (int size = 1; size < r.sensors; ++size) {
    for_each_subset(eligible, size, &budget, [&](const std::vector<int>& refs) {
      Candidate c;
      c.references = refs;
      std::vector<int> rove;
      for (int pad : remaining) {
        if (std::find(refs.begin(), refs.end(), pad) == refs.end()) rove.push_back(pad);
      }
      const size_t per = static_cast<size_t>(r.sensors - size);
      for (size_t i = 0; i < rove.size(); i += per) {
        std::vector<int> setup = refs;
        for (size_t j = i; j < std::min(rove.size(), i + per); ++j)
          setup.push_back(rove[j]);
        c.setups.push_back(setup);
      }
      if (r.already.empty() && c.setups.empty()) c.setups.push_back(refs);
      // Moves: every pad a sensor must newly occupy, after the first placement; when
      // replanning, a reference not occupied in the last setup is a move too.
      c.relocations = static_cast<int>(rove.size());
      if (r.already.empty()) {
        c.relocations -= static_cast<int>(std::min(rove.size(), per));
      } else {
        for (int pad : refs)
          c.relocations += last.count(pad) == 0 ? 1 : 0;
      }
      std::vector<std::vector<int>> all = r.already;
      all.insert(all.end(), c.setups.begin(), c.setups.end());
      c.modes = forecast(r, phi, index, all);
      c.identifiable = true;
      c.min_margin = kInf;
      for (const ModeForecast& f : c.modes) {
        c.identifiable = c.identifiable && f.identifiable;
        c.score = std::max(c.score, f.max_entry_stderr);
        c.min_margin = std::min(c.min_margin, f.sign_margin);
      }
      if (!have || better(c, best)) {
        best = c;
        have = true;
      }
    });
  }
  if (budget <= 0) {
    return make_error("more than " + std::to_string(r.max_candidate_sets) +
                      " reference sets to try: fewer candidate pads or more sensors per setup");
  }
  if (!have) return make_error("no reference set: " + std::to_string(eligible.size()) + " pads");
  if (!best.identifiable) {
    std::ostringstream os;
    os << "no reference set of up to " << (r.sensors - 1)
       << " pads makes every target mode identifiable (sign margin >= " << r.z_min << "):";
    for (const ModeForecast& f : best.modes) {
      if (!f.identifiable) os << " mode " << f.mode << " best margin " << f.sign_margin << ";";
    }
    return make_error(os.str());
  }
  LayoutPlan plan;
  plan.references = best.references;
  for (auto& s : best.setups) {
    PlannedSetup p;
    p.pads = s;
    p.references = best.references;
    plan.setups.push_back(std::move(p));
  }
  plan.relocations = best.relocations;
  plan.modes = best.modes;
  plan.score = best.score;
  std::ostringstream why;
  why << "reference pad" << (best.references.size() > 1 ? "s" : "");
  for (int pad : best.references)
    why << " " << pad;
  why << ": the fewest setups (" << best.setups.size() << ") with every target mode's sign "
      << "observable; weakest sign margin " << best.min_margin << " (mode";
  for (const ModeForecast& f : best.modes) {
    if (f.sign_margin <= best.min_margin + 1e-12) why << " " << f.mode;
  }
  why << "), largest predicted entry error " << best.score;
  plan.reason = why.str();
  return plan;
}

Result<PriorFile> load_prior(const std::string& path) {
  std::ifstream in;
  if (auto e = open_input(path, kMaxSmallInputBytes, in)) return *e;
  return parse_prior(in, path);
}

Result<PriorFile> parse_prior(std::istream& in, const std::string& path) {
  PriorFile out;
  std::string line;
  int line_no = 0;
  bool magic = false, header = false;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line_no == 1) magic = line == "# perch-mode-prior v1";
      continue;
    }
    if (!magic) return make_error(path + ":1: not a perch-mode-prior v1 file (first line)");
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ','))
      cells.push_back(cell);
    if (!header) {
      if (cells.size() < 3 || cells[0] != "pad" || cells[1] != "pos_m") {
        return make_error(where + "header must be pad,pos_m,mode_<n>,...");
      }
      for (size_t c = 2; c < cells.size(); ++c) {
        if (cells[c].rfind("mode_", 0) != 0)
          return make_error(where + "column \"" + cells[c] + "\": expected mode_<n>");
        try {
          size_t used = 0;
          const int n = std::stoi(cells[c].substr(5), &used);
          if (used != cells[c].size() - 5 || n < 1) throw std::invalid_argument("mode");
          out.modes.push_back(n);
        } catch (const std::exception&) {
          return make_error(where + "column \"" + cells[c] + "\": mode number >= 1 expected");
        }
      }
      header = true;
      continue;
    }
    if (cells.size() != out.modes.size() + 2) {
      return make_error(where + std::to_string(cells.size()) + " columns, header has " +
                        std::to_string(out.modes.size() + 2));
    }
    std::vector<double> values;
    for (size_t c = 0; c < cells.size(); ++c) {
      try {
        size_t used = 0;
        const double v = std::stod(cells[c], &used);
        if (used != cells[c].size() || !std::isfinite(v)) throw std::invalid_argument("v");
        values.push_back(v);
      } catch (const std::exception&) {
        return make_error(where + "column " + std::to_string(c + 1) + ": \"" + cells[c] +
                          "\" is not a finite number");
      }
    }
    if (values[0] != std::floor(values[0]) || values[0] < 1 || values[0] > 1e6) {
      return make_error(where + "pad id must be an integer in [1, 1000000]");
    }
    out.pads.push_back(static_cast<int>(values[0]));
    out.pos_m.push_back(values[1]);
    rows.push_back(std::vector<double>(values.begin() + 2, values.end()));
  }
  if (!magic) return make_error(path + ":1: not a perch-mode-prior v1 file (first line)");
  if (rows.empty()) return make_error(path + ": no pad rows");
  out.prior.resize(static_cast<Eigen::Index>(rows.size()),
                   static_cast<Eigen::Index>(out.modes.size()));
  for (size_t i = 0; i < rows.size(); ++i) {
    for (size_t m = 0; m < out.modes.size(); ++m) {
      out.prior(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(m)) = rows[i][m];
    }
  }
  return out;
}

}  // namespace perch::modal
