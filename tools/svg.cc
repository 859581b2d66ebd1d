#include "tools/svg.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace kinoplan {
namespace {

// Workspace -> pixel transform (y up).
struct View {
  Eigen::Vector2d min, max;
  double scale, margin;
  double X(double x) const { return margin + (x - min.x()) * scale; }
  double Y(double y) const { return margin + (max.y() - y) * scale; }
};

// `stride` > 1 keeps every stride-th point (and the last): tree edges are
// drawn from their 0.05 s samples, and a 1000-node tree at full density
// makes a 0.5 MB picture.
std::string Polyline(const View& v, const std::vector<Eigen::Vector2d>& pts, const char* style,
                     int stride = 1) {
  std::string s = "<polyline points=\"";
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i % stride != 0 && i + 1 != pts.size()) continue;
    absl::StrAppendFormat(&s, "%.1f,%.1f ", v.X(pts[i].x()), v.Y(pts[i].y()));
  }
  absl::StrAppend(&s, "\" style=\"fill:none;", style, "\"/>\n");
  return s;
}

std::vector<Eigen::Vector2d> Positions(const System& system, const Trajectory& t) {
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(t.size());
  for (const auto& x : t.x) pts.push_back(system.Position(x));
  return pts;
}

std::string Escape(const std::string& in) {
  std::string out;
  for (char c : in) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

}  // namespace

std::string PlanSvg(const Scenario& scenario, const System& system, const PlannerResult& result,
                    const std::string& title, const Trajectory* refined) {
  View v;
  v.min = scenario.workspace_min;
  v.max = scenario.workspace_max;
  const Eigen::Vector2d ext = v.max - v.min;
  v.scale = 700.0 / std::max(ext.x(), ext.y());
  v.margin = 30;
  const double w = 2 * v.margin + ext.x() * v.scale, h = 2 * v.margin + ext.y() * v.scale + 20;
  std::string s = absl::StrFormat(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
      "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\">\n",
      w, h, w, h);
  absl::StrAppendFormat(&s, "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n",
                        w, h);
  absl::StrAppendFormat(&s,
                        "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
                        "fill=\"#fafafa\" stroke=\"black\" stroke-width=\"1.5\"/>\n",
                        v.X(v.min.x()), v.Y(v.max.y()), ext.x() * v.scale, ext.y() * v.scale);
  for (const Obstacle& o : scenario.obstacles) {
    if (const Circle* c = std::get_if<Circle>(&o.shape)) {
      absl::StrAppendFormat(&s, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"#555\"/>\n",
                            v.X(c->center.x()), v.Y(c->center.y()), c->radius * v.scale);
    } else if (const Box* b = std::get_if<Box>(&o.shape)) {
      absl::StrAppendFormat(&s,
                            "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
                            "fill=\"#555\"/>\n",
                            v.X(b->min.x()), v.Y(b->max.y()), (b->max.x() - b->min.x()) * v.scale,
                            (b->max.y() - b->min.y()) * v.scale);
    }
  }
  for (const Eigen::Vector2d& p : result.samples) {
    absl::StrAppendFormat(&s, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"1.3\" fill=\"#9ab\"/>\n",
                          v.X(p.x()), v.Y(p.y()));
  }
  for (int i = 1; i < result.tree.size(); ++i) {
    s += Polyline(v, Positions(system, result.tree.EdgeTrajectory(i)),
                  "stroke:#6a8fbf;stroke-width:0.7;stroke-opacity:0.75", /*stride=*/2);
  }
  if (result.solved()) {
    s += Polyline(v, Positions(system, result.solution),
                  refined != nullptr ? "stroke:#e0201b;stroke-width:2;stroke-dasharray:6,4"
                                     : "stroke:#e0201b;stroke-width:3");
  }
  if (refined != nullptr) {
    s += Polyline(v, Positions(system, *refined), "stroke:#1f3fbf;stroke-width:3");
  }
  const Eigen::Vector2d start = system.Position(scenario.start);
  absl::StrAppendFormat(&s,
                        "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"6\" fill=\"#1a9e3a\" "
                        "stroke=\"black\"/>\n",
                        v.X(start.x()), v.Y(start.y()));
  absl::StrAppendFormat(&s,
                        "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"#f5b800\" "
                        "fill-opacity=\"0.6\" stroke=\"#b08000\"/>\n",
                        v.X(scenario.goal_position.x()), v.Y(scenario.goal_position.y()),
                        std::max(3.0, scenario.goal_tolerance * v.scale));
  absl::StrAppendFormat(&s, "<text x=\"%.0f\" y=\"%.0f\" font-size=\"14\">%s</text>\n", v.margin,
                        h - 12, Escape(title));
  s += "</svg>\n";
  return s;
}

std::string CompareSvg(const std::string& title, const std::vector<CompareCurve>& curves) {
  static const char* kColors[] = {"#e0201b", "#1f5fbf", "#1a9e3a", "#9b30c0", "#e08a00",
                                  "#17a2b8", "#8c564b", "#e377c2", "#555555"};
  double tmin = std::numeric_limits<double>::infinity(), tmax = 0, cmin = tmin, cmax = 0;
  for (const auto& c : curves) {
    for (size_t i = 0; i < c.time_s.size(); ++i) {
      if (!(c.time_s[i] > 0) || !std::isfinite(c.median[i])) continue;
      tmin = std::min(tmin, c.time_s[i]);
      tmax = std::max(tmax, c.time_s[i]);
      cmin = std::min(cmin, std::isfinite(c.q25[i]) ? c.q25[i] : c.median[i]);
      cmax = std::max(cmax, std::isfinite(c.q75[i]) ? c.q75[i] : c.median[i]);
    }
  }
  if (!(tmax > 0)) {
    tmin = 1e-3;
    tmax = 1;
    cmin = 0;
    cmax = 1;
  }
  const double lx0 = std::floor(std::log10(tmin)), lx1 = std::ceil(std::log10(tmax));
  const double pad = 0.05 * (cmax - cmin + 1e-9);
  const double y0 = std::max(0.0, cmin - pad), y1 = cmax + pad;
  const double W = 760, H = 480, L = 70, R = 20, T = 40, B = 60;
  auto X = [&](double t) { return L + (std::log10(t) - lx0) / (lx1 - lx0) * (W - L - R); };
  auto Y = [&](double c) { return T + (y1 - c) / (y1 - y0) * (H - T - B); };
  std::string s = absl::StrFormat(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
      "font-family=\"sans-serif\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
      W, H);
  absl::StrAppendFormat(&s, "<text x=\"%.0f\" y=\"24\" font-size=\"16\">%s</text>\n", L,
                        Escape(title));
  // Axes, ticks, grid.
  absl::StrAppendFormat(&s,
                        "<rect x=\"%.0f\" y=\"%.0f\" width=\"%.0f\" height=\"%.0f\" fill=\"none\" "
                        "stroke=\"black\"/>\n",
                        L, T, W - L - R, H - T - B);
  for (double e = lx0; e <= lx1 + 1e-9; e += 1) {
    const double x = X(std::pow(10.0, e));
    absl::StrAppendFormat(&s,
                          "<line x1=\"%.1f\" y1=\"%.0f\" x2=\"%.1f\" y2=\"%.0f\" stroke=\"#ddd\"/>\n"
                          "<text x=\"%.1f\" y=\"%.0f\" font-size=\"12\" text-anchor=\"middle\">"
                          "%g</text>\n",
                          x, T, x, H - B, x, H - B + 18, std::pow(10.0, e));
  }
  for (int k = 0; k <= 5; ++k) {
    const double c = y0 + (y1 - y0) * k / 5;
    absl::StrAppendFormat(&s,
                          "<line x1=\"%.0f\" y1=\"%.1f\" x2=\"%.0f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n"
                          "<text x=\"%.0f\" y=\"%.1f\" font-size=\"12\" text-anchor=\"end\">%.3g"
                          "</text>\n",
                          L, Y(c), W - R, Y(c), L - 6, Y(c) + 4, c);
  }
  absl::StrAppendFormat(&s,
                        "<text x=\"%.0f\" y=\"%.0f\" font-size=\"13\" text-anchor=\"middle\">"
                        "planning time [s] (log scale)</text>\n",
                        (L + W - R) / 2, H - 18);
  absl::StrAppendFormat(&s,
                        "<text x=\"18\" y=\"%.0f\" font-size=\"13\" text-anchor=\"middle\" "
                        "transform=\"rotate(-90 18 %.0f)\">solution cost (median, IQR band)"
                        "</text>\n",
                        (T + H - B) / 2, (T + H - B) / 2);
  for (size_t ci = 0; ci < curves.size(); ++ci) {
    const CompareCurve& c = curves[ci];
    const char* color = kColors[ci % (sizeof(kColors) / sizeof(kColors[0]))];
    std::string upper, lower, line;
    std::vector<size_t> ok;
    for (size_t i = 0; i < c.time_s.size(); ++i) {
      if (c.time_s[i] > 0 && std::isfinite(c.median[i])) ok.push_back(i);
    }
    for (size_t i : ok) {
      const double hi = std::isfinite(c.q75[i]) ? c.q75[i] : y1;
      absl::StrAppendFormat(&upper, "%.1f,%.1f ", X(c.time_s[i]), Y(std::min(hi, y1)));
      absl::StrAppendFormat(&line, "%.1f,%.1f ", X(c.time_s[i]), Y(c.median[i]));
    }
    for (auto it = ok.rbegin(); it != ok.rend(); ++it) {
      absl::StrAppendFormat(&lower, "%.1f,%.1f ", X(c.time_s[*it]), Y(c.q25[*it]));
    }
    if (!ok.empty()) {
      absl::StrAppendFormat(&s,
                            "<polygon points=\"%s%s\" fill=\"%s\" fill-opacity=\"0.18\" "
                            "stroke=\"none\"/>\n",
                            upper, lower, color);
      absl::StrAppendFormat(&s,
                            "<polyline points=\"%s\" fill=\"none\" stroke=\"%s\" "
                            "stroke-width=\"2.2\"/>\n",
                            line, color);
      for (size_t i : ok) {
        absl::StrAppendFormat(&s, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2.5\" fill=\"%s\"/>\n",
                              X(c.time_s[i]), Y(c.median[i]), color);
      }
    }
    const double ly = T + 18 + 20 * ci;
    absl::StrAppendFormat(&s,
                          "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"%s\" "
                          "stroke-width=\"3\"/><text x=\"%.0f\" y=\"%.0f\" font-size=\"13\">%s"
                          "</text>\n",
                          W - R - 170, ly, W - R - 145, ly, color, W - R - 138, ly + 4,
                          Escape(c.planner));
  }
  s += "</svg>\n";
  return s;
}

}  // namespace kinoplan
