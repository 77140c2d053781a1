// The simulation's pictures, written as SVG text (no plotting library at run time). Every number
// is printed with fixed decimals, so a run's pictures are byte-identical from run to run.
#include <algorithm>

#include <fmt/format.h>

#include "detail/simulate.h"

namespace fas {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

constexpr double kLeft = 90, kWidth = 1000, kLane = 34, kTop = 40;

std::string header(double w, double h, const std::string& title) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"10\" y=\"22\" font-size=\"14\">{}</text>\n",
      w, h, w, h, escape(title));
}

// A time axis under the lanes: ticks at a round step.
std::string axis(double y, double end, double scale) {
  std::string out = fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"black\"/>\n", kLeft, y,
                                kLeft + end * scale, y);
  double step = 1;
  while (end / step > 12) step *= step == 1 || static_cast<int>(step) % 2 == 0 ? 2.5 : 2;
  for (double t = 0; t <= end + 1e-9; t += step)
    out += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"black\"/>"
                       "<text x=\"{0:.2f}\" y=\"{3:.2f}\" text-anchor=\"middle\">{4}</text>\n",
                       kLeft + t * scale, y, y + 4, y + 16, fmt::format("{:g}", t));
  return out;
}

}  // namespace

std::string gantt_svg(const SimReport& r) {
  double end = std::max(r.end.units(), 1.0), scale = kWidth / end;
  std::size_t lanes = r.robots.size() + 2;  // robots, the buffer, the conveyor
  double h = kTop + static_cast<double>(lanes) * kLane + 40;
  std::string out = header(kLeft + kWidth + 60, h,
                           fmt::format("{}: {} products in {} ({} policy)", r.completed ? "completed" : "stopped", r.finished(),
                                       r.end.text(), r.policy));
  auto lane_y = [&](std::size_t i) { return kTop + static_cast<double>(i) * kLane; };
  for (std::size_t i = 0; i < r.robots.size(); ++i)
    out += fmt::format("<text x=\"8\" y=\"{:.2f}\">{}</text>\n", lane_y(i) + kLane / 2 + 4, escape(r.robots[i].robot));
  out += fmt::format("<text x=\"8\" y=\"{:.2f}\">buffer</text>\n", lane_y(r.robots.size()) + kLane / 2 + 4);
  out += fmt::format("<text x=\"8\" y=\"{:.2f}\">arrivals</text>\n", lane_y(r.robots.size() + 1) + kLane / 2 + 4);
  for (const SimFiring& f : r.firings) {
    if (f.duration == Time()) continue;
    for (const std::string& robot : f.robots) {
      auto it = std::find_if(r.robots.begin(), r.robots.end(), [&](const RobotUse& u) { return u.robot == robot; });
      if (it == r.robots.end()) continue;
      double y = lane_y(static_cast<std::size_t>(it - r.robots.begin())) + 4;
      double x = kLeft + f.start.units() * scale, w = std::max(0.5, f.duration.units() * scale);
      std::string label = f.action.size() > 2 ? f.action.substr(1, f.action.size() - 2) : f.action;
      out += fmt::format("<g><title>{} at {} for {}</title><rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" "
                         "fill=\"{}\" stroke=\"#333\" stroke-width=\"0.5\"/>",
                         escape(f.action), f.start.text(), f.duration.text(), x, y, w, kLane - 8,
                         f.productive ? "#4a78b5" : "#b8cde6");
      // The verb, when the bar has room for it.
      std::string verb = label.substr(0, label.find(' '));
      if (w > 7.0 * static_cast<double>(verb.size()))
        out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"9\" fill=\"{}\">{}</text>", x + 2, y + 15,
                           f.productive ? "white" : "black", escape(verb));
      out += "</g>\n";
    }
  }
  // The buffer's occupancy as a step area, full lane height at its maximum.
  double by = lane_y(r.robots.size()), bh = kLane - 8;
  std::int64_t top = std::max<std::int64_t>(r.buffer_max, 1);
  for (std::size_t i = 0; i < r.buffer.size(); ++i) {
    double t0 = r.buffer[i].first.units(), t1 = i + 1 < r.buffer.size() ? r.buffer[i + 1].first.units() : r.end.units();
    double hh = bh * static_cast<double>(r.buffer[i].second) / static_cast<double>(top);
    if (hh > 0)
      out += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#e0a040\"/>\n",
                         kLeft + t0 * scale, by + 4 + bh - hh, std::max(0.0, (t1 - t0) * scale), hh);
  }
  out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"9\">max {}</text>\n", kLeft + kWidth + 2, by + 14, r.buffer_max);
  double ay = lane_y(r.robots.size() + 1);
  for (const Arrival& a : r.arrivals)
    out += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"#2a7\"><title>{3} of {4} at {5}</title></line>\n",
                       kLeft + a.at.units() * scale, ay + 6, ay + kLane - 6, escape(a.part), escape(a.unit), a.at.text());
  out += axis(lane_y(lanes) + 4, end, scale);
  return out + "</svg>\n";
}

std::string report_svg(const SimReport& r) {
  double bar = 22, chart_top = kTop + static_cast<double>(r.robots.size()) * (bar + 10) + 40, chart_h = 160;
  double h = chart_top + chart_h + 50;
  std::string out = header(kLeft + kWidth + 60, h, fmt::format("utilisation and buffer ({} policy, {} products)", r.policy, r.finished()));
  double total = std::max(r.end.units(), 1e-9);
  const char* colours[] = {"#4a78b5", "#b8cde6", "#d9534f", "#dddddd"};
  const char* names[] = {"productive", "non-productive", "blocked", "idle"};
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    const RobotUse& u = r.robots[i];
    double y = kTop + static_cast<double>(i) * (bar + 10);
    double shares[] = {u.productive.units() / total, (u.busy - std::min(u.busy, u.productive)).units() / total,
                       u.blocked.units() / total, u.idle.units() / total};
    out += fmt::format("<text x=\"8\" y=\"{:.2f}\">{}</text>\n", y + 15, escape(u.robot));
    double x = kLeft;
    for (int k = 0; k < 4; ++k) {
      double w = shares[k] * kWidth;
      out += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\"><title>{} {:.1f}%</title></rect>\n",
                         x, y, w, bar, colours[k], names[k], 100 * shares[k]);
      if (w > 40)
        out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"10\">{:.1f}%</text>\n", x + 3, y + 15, 100 * shares[k]);
      x += w;
    }
  }
  double ly = kTop + static_cast<double>(r.robots.size()) * (bar + 10) + 8;
  for (int k = 0; k < 4; ++k)
    out += fmt::format("<rect x=\"{0:.2f}\" y=\"{1:.2f}\" width=\"10\" height=\"10\" fill=\"{2}\"/><text x=\"{3:.2f}\" y=\"{4:.2f}\">{5}</text>\n",
                       kLeft + k * 140.0, ly, colours[k], kLeft + k * 140.0 + 14, ly + 9, names[k]);
  // The buffer's occupancy over time.
  double scale = kWidth / total;
  std::int64_t top = std::max<std::int64_t>(r.buffer_max, 1);
  std::string path;
  double prev_y = chart_top + chart_h;
  path += fmt::format("M{:.2f},{:.2f}", kLeft, prev_y);
  for (std::size_t i = 0; i < r.buffer.size(); ++i) {
    double x = kLeft + r.buffer[i].first.units() * scale;
    double y = chart_top + chart_h - chart_h * static_cast<double>(r.buffer[i].second) / static_cast<double>(top);
    path += fmt::format(" L{:.2f},{:.2f} L{:.2f},{:.2f}", x, prev_y, x, y);
    prev_y = y;
  }
  path += fmt::format(" L{:.2f},{:.2f}", kLeft + r.end.units() * scale, prev_y);
  out += fmt::format("<text x=\"8\" y=\"{:.2f}\">buffer</text>\n", chart_top + 12);
  out += fmt::format("<text x=\"8\" y=\"{:.2f}\" font-size=\"9\">mean {:.3f}, max {}</text>\n", chart_top + 26, r.buffer_mean, r.buffer_max);
  out += fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"#e0a040\" stroke-width=\"1.5\"/>\n", path);
  out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\" font-size=\"9\">{}</text>\n", kLeft - 4, chart_top + 4, top);
  out += axis(chart_top + chart_h, total, scale);
  return out + "</svg>\n";
}

}  // namespace fas
