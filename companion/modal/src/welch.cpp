// SPDX-License-Identifier: BSD-3-Clause
#include "perch/modal/welch.hpp"

#include <cmath>
#include <opencv2/core.hpp>

namespace perch::modal {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<double> make_window(Window w, int n) {
  std::vector<double> out(static_cast<size_t>(n), 1.0);
  // Periodic (DFT-even) windows, the usual choice for spectral estimation.
  for (int i = 0; i < n; ++i) {
    const double c = std::cos(2.0 * kPi * i / n);
    if (w == Window::kHann) out[static_cast<size_t>(i)] = 0.5 - 0.5 * c;
    if (w == Window::kHamming) out[static_cast<size_t>(i)] = 0.54 - 0.46 * c;
  }
  return out;
}

int hop_of(const WelchOptions& o) {
  return o.segment_length - static_cast<int>(std::lround(o.overlap * o.segment_length));
}
}  // namespace

bool parse_window(const std::string& name, Window* window) {
  if (name == "hann")
    *window = Window::kHann;
  else if (name == "hamming")
    *window = Window::kHamming;
  else if (name == "rect")
    *window = Window::kRectangular;
  else
    return false;
  return true;
}

const char* to_string(Window window) {
  switch (window) {
    case Window::kHann:
      return "hann";
    case Window::kHamming:
      return "hamming";
    case Window::kRectangular:
      return "rect";
  }
  return "?";
}

long required_samples(const WelchOptions& o) {
  return static_cast<long>(o.segment_length) +
         static_cast<long>(o.min_segments - 1) * static_cast<long>(hop_of(o));
}

Result<CrossSpectrum> welch_csd(const Eigen::MatrixXd& samples, double sample_rate_hz,
                                const WelchOptions& o) {
  if (o.segment_length < 8) return make_error("segment length must be at least 8 samples");
  if (!(o.overlap >= 0.0 && o.overlap < 1.0)) return make_error("overlap must be in [0, 1)");
  if (o.min_segments < 1) return make_error("min_segments must be >= 1");
  const int hop = hop_of(o);
  if (hop < 1) return make_error("overlap leaves no hop between segments");
  const long n = static_cast<long>(samples.rows());
  if (n < required_samples(o)) {
    return make_error("record too short for the requested resolution: " + std::to_string(n) +
                      " samples, segments of " + std::to_string(o.segment_length) + " (" +
                      std::to_string(sample_rate_hz / o.segment_length) + " Hz) with " +
                      std::to_string(o.min_segments) + " averages need " +
                      std::to_string(required_samples(o)));
  }
  const int len = o.segment_length;
  const int lines = len / 2 + 1;
  const auto ch = static_cast<Eigen::Index>(samples.cols());
  const std::vector<double> w = make_window(o.window, len);
  double w2 = 0.0;
  for (double v : w)
    w2 += v * v;

  CrossSpectrum out;
  out.sample_rate_hz = sample_rate_hz;
  out.resolution_hz = sample_rate_hz / len;
  out.csd.assign(static_cast<size_t>(lines), Eigen::MatrixXcd::Zero(ch, ch));
  for (int m = 0; m < lines; ++m)
    out.freq_hz.push_back(m * out.resolution_hz);

  cv::Mat segment(1, len, CV_64F);
  cv::Mat spectrum;
  Eigen::MatrixXcd x(ch, lines);
  int k = 0;
  for (long start = 0; start + len <= n; start += hop, ++k) {
    for (Eigen::Index c = 0; c < ch; ++c) {
      const double mean = o.remove_mean ? samples.col(c).segment(start, len).mean() : 0.0;
      auto* row = segment.ptr<double>(0);
      for (int i = 0; i < len; ++i) {
        row[i] = (samples(start + i, c) - mean) * w[static_cast<size_t>(i)];
      }
      cv::dft(segment, spectrum, cv::DFT_COMPLEX_OUTPUT);
      const auto* s = spectrum.ptr<cv::Vec2d>(0);
      for (int m = 0; m < lines; ++m)
        x(c, m) = {s[m][0], s[m][1]};
    }
    for (int m = 0; m < lines; ++m) {
      out.csd[static_cast<size_t>(m)].noalias() += x.col(m) * x.col(m).adjoint();
    }
  }
  out.segments = k;
  for (int m = 0; m < lines; ++m) {
    const double edge = (m == 0 || (len % 2 == 0 && m == len / 2)) ? 1.0 : 2.0;
    out.csd[static_cast<size_t>(m)] *= edge / (k * sample_rate_hz * w2);
  }
  return out;
}

}  // namespace perch::modal
