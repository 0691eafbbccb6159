// SPDX-License-Identifier: BSD-3-Clause
// JSON report of a modal analysis (format "perch-modal v1"): options, per-mode frequency,
// damping, per-setup estimates, stitched shape, the Table-2-like comparison with theory and
// the MAC, warnings, and (optionally) the singular-value spectra for the plots.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "perch/modal/analysis.hpp"

namespace perch::modal {

nlohmann::json to_json(const ModalAnalysis& analysis, const AnalysisOptions& options,
                       const std::vector<std::string>& record_paths, bool include_spectra);

/// Human-readable summary: frequencies, damping, the Table-2-like table and MAC per mode.
std::string summary_table(const ModalAnalysis& analysis);

}  // namespace perch::modal
