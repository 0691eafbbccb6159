// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/pad_print.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "perch/companion/png_gray.hpp"
#include "perch/geometry/tag_bitmap.hpp"

namespace perch::companion {
namespace {

constexpr double kLegendHeight_m = 0.035;  // strip below the board
constexpr double kScaleBar_m = 0.10;

Eigen::Vector2d xy(const Eigen::Vector3d& p) {
  return p.head<2>();
}

}  // namespace

Expected<PadDrawing> draw_pad(const PadLayout& pad, double margin_m) {
  PadDrawing d;
  d.xmin = d.ymin = 1e9;
  d.xmax = d.ymax = -1e9;
  double nearest = 1e9;  // from M to the nearest outer square, for the cross
  char line[160];
  std::snprintf(line, sizeof line, "%s  %s  print at 100%%: the bar below must measure 10 cm",
                pad.name.empty() ? "pad" : pad.name.c_str(), pad.family.name.c_str());
  d.legend.push_back(line);
  for (const auto& tag : pad.tags) {
    const auto bitmap = geometry::tag_bitmap(pad.family.name, tag.id);
    if (!bitmap)
      return make_error(pad.family.name + ": no bitmap for id " + std::to_string(tag.id));
    const int total = bitmap->width;
    const double module = tag.side_m / pad.family.width_at_border;
    const double half = module * total / 2.0;
    for (int r = 0; r < total; ++r) {
      for (int c = 0; c < total; ++c) {
        if (bitmap->at(r, c)) continue;
        const double u0 = c * module - half, u1 = u0 + module;
        const double v0 = r * module - half, v1 = v0 + module;
        d.black.push_back({xy(tag_point_pad_m(tag, u0, v0)), xy(tag_point_pad_m(tag, u1, v0)),
                           xy(tag_point_pad_m(tag, u1, v1)), xy(tag_point_pad_m(tag, u0, v1))});
      }
    }
    const auto outer = tag_corners_pad_m(tag, pad.outer_side_m(tag));
    double txmin = 1e9, txmax = -1e9, tymin = 1e9, tymax = -1e9;
    for (const auto& p : outer) {
      txmin = std::min(txmin, p.x());
      txmax = std::max(txmax, p.x());
      tymin = std::min(tymin, p.y());
      tymax = std::max(tymax, p.y());
    }
    d.xmin = std::min(d.xmin, txmin);
    d.xmax = std::max(d.xmax, txmax);
    d.ymin = std::min(d.ymin, tymin);
    d.ymax = std::max(d.ymax, tymax);
    // Chebyshev distance from M to the tag's box: the cross fits below it.
    const double dx = std::max({txmin, -txmax, 0.0});
    const double dy = std::max({tymin, -tymax, 0.0});
    nearest = std::min(nearest, std::max(dx, dy));
    std::snprintf(line, sizeof line, "id %d: %.1f cm at (%.4f, %.4f) m, yaw %.1f deg", tag.id,
                  tag.side_m * 100.0, tag.centre_pad_m.x(), tag.centre_pad_m.y(),
                  tag.yaw_rad * 180.0 / M_PI);
    d.legend.push_back(line);
  }
  d.xmin -= margin_m;
  d.xmax += margin_m;
  d.ymin -= margin_m;
  d.ymax += margin_m;
  const double arm = std::clamp(nearest - 0.002, 0.0, 0.01);
  d.cross_x = {Eigen::Vector2d(-arm, 0.0), Eigen::Vector2d(arm, 0.0)};
  d.cross_y = {Eigen::Vector2d(0.0, -arm), Eigen::Vector2d(0.0, arm)};
  d.legend.push_back("+ marks the landing point M (pad origin); pad x points up the page");
  return d;
}

namespace {

Status write_png(const PadDrawing& d, const std::string& path, double dpi) {
  const double ppm = dpi / 0.0254;
  const double width_m = d.ymax - d.ymin;
  const double height_m = d.xmax - d.xmin + kLegendHeight_m;
  const int w = static_cast<int>(std::ceil(width_m * ppm));
  const int h = static_cast<int>(std::ceil(height_m * ppm));
  if (w <= 0 || h <= 0 || static_cast<double>(w) * h > 4e8) {
    return make_error(path + ": image of " + std::to_string(w) + "x" + std::to_string(h) +
                      " px is not reasonable; lower --dpi");
  }
  cv::Mat img(h, w, CV_8UC1, cv::Scalar(255));
  // Pad (x, y) to pixel: column from y, row from x (x up the page).
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point2d((p.y() - d.ymin) * ppm, (d.xmax - p.x()) * ppm);
  };
  constexpr int kShift = 8;  // sub-pixel vertices for fillConvexPoly
  for (const auto& q : d.black) {
    cv::Point pts[4];
    for (int i = 0; i < 4; ++i) {
      const cv::Point2d p = px(q[i]) * (1 << kShift);
      pts[i] = cv::Point(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    }
    cv::fillConvexPoly(img, pts, 4, cv::Scalar(0), cv::LINE_8, kShift);
  }
  const int lw = std::max(1, static_cast<int>(std::lround(d.cross_width_m * ppm)));
  cv::line(img, px(d.cross_x[0]), px(d.cross_x[1]), cv::Scalar(0), lw);
  cv::line(img, px(d.cross_y[0]), px(d.cross_y[1]), cv::Scalar(0), lw);
  cv::rectangle(img, cv::Point(0, 0), cv::Point(w - 1, static_cast<int>((d.xmax - d.xmin) * ppm)),
                cv::Scalar(160), 1);
  const double text_h = 0.0025 * ppm;
  const double scale = text_h / 22.0;  // Hershey simplex cap height ~ 22 px at scale 1
  double y = (d.xmax - d.xmin) * ppm + 1.5 * text_h;
  for (const auto& s : d.legend) {
    cv::putText(img, s, cv::Point(static_cast<int>(0.004 * ppm), static_cast<int>(y)),
                cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0), std::max(1, lw / 2));
    y += 1.6 * text_h;
  }
  const int bar_y = static_cast<int>(y);
  cv::rectangle(img, cv::Point(static_cast<int>(0.004 * ppm), bar_y),
                cv::Point(static_cast<int>((0.004 + kScaleBar_m) * ppm), bar_y + lw * 2),
                cv::Scalar(0), cv::FILLED);
  return write_png_gray(img, path, dpi);  // with its resolution: prints at true scale
}

// A minimal PDF 1.4: one page, one content stream of filled paths and
// Helvetica text, in points (1/72 in) with the origin at the bottom left.
Status write_pdf(const PadDrawing& d, const std::string& path) {
  constexpr double kPtPerM = 72.0 / 0.0254;
  const double width_pt = (d.ymax - d.ymin) * kPtPerM;
  const double board_pt = (d.xmax - d.xmin) * kPtPerM;
  const double height_pt = board_pt + kLegendHeight_m * kPtPerM;
  auto pt = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d((p.y() - d.ymin) * kPtPerM,
                           (p.x() - d.xmin) * kPtPerM + kLegendHeight_m * kPtPerM);
  };
  std::ostringstream content;
  content.setf(std::ios::fixed);
  content.precision(3);
  content << "0 g\n";
  for (const auto& q : d.black) {
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d p = pt(q[i]);
      content << p.x() << ' ' << p.y() << (i == 0 ? " m\n" : " l\n");
    }
    content << "h f\n";
  }
  content << d.cross_width_m * kPtPerM << " w 0 G\n";
  for (const auto* arm : {&d.cross_x, &d.cross_y}) {
    const Eigen::Vector2d a = pt((*arm)[0]), b = pt((*arm)[1]);
    content << a.x() << ' ' << a.y() << " m " << b.x() << ' ' << b.y() << " l S\n";
  }
  content << "0.6 G 0.5 w 0 " << kLegendHeight_m * kPtPerM << ' ' << width_pt << ' ' << board_pt
          << " re S\n";
  const double text_pt = 0.0025 * kPtPerM * 1.4;
  double y = kLegendHeight_m * kPtPerM - 1.5 * text_pt;
  for (const auto& s : d.legend) {
    std::string esc;
    for (char c : s) {
      if (c == '(' || c == ')' || c == '\\') esc += '\\';
      esc += c;
    }
    content << "BT /F1 " << text_pt << " Tf " << 0.004 * kPtPerM << ' ' << y << " Td (" << esc
            << ") Tj ET\n";
    y -= 1.3 * text_pt;
  }
  content << 0.004 * kPtPerM << ' ' << y - 2.0 << ' ' << kScaleBar_m * kPtPerM << " 2 re f\n";

  const std::string stream = content.str();
  std::vector<std::string> objects;
  objects.push_back("<< /Type /Catalog /Pages 2 0 R >>");
  objects.push_back("<< /Type /Pages /Kids [3 0 R] /Count 1 >>");
  std::ostringstream page;
  page.setf(std::ios::fixed);
  page.precision(3);
  page << "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " << width_pt << ' ' << height_pt
       << "] /Contents 4 0 R /Resources << /Font << /F1 5 0 R >> >> >>";
  objects.push_back(page.str());
  objects.push_back("<< /Length " + std::to_string(stream.size()) + " >>\nstream\n" + stream +
                    "endstream");
  objects.push_back("<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica >>");

  std::string pdf = "%PDF-1.4\n%\xE2\xE3\xCF\xD3\n";
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    offsets.push_back(pdf.size());
    pdf += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
  }
  const std::size_t xref = pdf.size();
  pdf += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
  for (std::size_t off : offsets) {
    char entry[24];
    std::snprintf(entry, sizeof entry, "%010zu 00000 n \n", off);
    pdf += entry;
  }
  pdf += "trailer\n<< /Size " + std::to_string(objects.size() + 1) +
         " /Root 1 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
  std::ofstream out(path, std::ios::binary);
  if (!out.write(pdf.data(), static_cast<std::streamsize>(pdf.size()))) {
    return make_error(path + ": cannot write PDF");
  }
  return ok_status();
}

}  // namespace

Status write_pad(const PadDrawing& drawing, const std::string& path, double dpi) {
  auto ends_with = [&](const char* ext) {
    const std::string e(ext);
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends_with(".png")) {
    if (!(dpi >= 50.0 && dpi <= 2400.0)) return make_error("--dpi must be within 50..2400");
    return write_png(drawing, path, dpi);
  }
  if (ends_with(".pdf")) return write_pdf(drawing, path);
  return make_error(path + ": output must end in .png or .pdf");
}

}  // namespace perch::companion
