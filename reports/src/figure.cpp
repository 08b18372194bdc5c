// Drawing a figure with gnuplot: a tidy CSV (panel,series,x,y,y_low,y_high) that the reader
// can open, a script file, `gnuplot script` with its exit status and stderr checked, and the
// SVG read back for inlining.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "figure.hpp"
#include "rot_reports/report.hpp"

namespace rot::reports {
namespace {

// Okabe & Ito's colour-blind-safe palette (yellow replaced by a dark wine for contrast on
// white paper).
constexpr const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                    "#E69F00", "#56B4E9", "#000000", "#882255"};

std::string gp_string(const std::string& s) {
  // A gnuplot double-quoted string: escape backslash and quote.
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : "NaN"; }

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size())
    s.replace(pos, from.size(), to);
}

}  // namespace

bool draw(Figure& fig, const std::filesystem::path& out_dir, const std::string& gnuplot) {
  namespace fs = std::filesystem;
  // gnuplot splits on every comma (it does not read CSV quoting), so a series name, which
  // the script matches as a field, must not contain one.
  for (Panel& panel : fig.panels)
    for (Series& s : panel.series)
      for (char& c : s.name)
        if (c == ',' || c == '"') c = ';';
  fig.data_file = "data/" + fig.id + ".csv";
  fig.svg_file = "figures/" + fig.id + ".svg";
  fs::create_directories(out_dir / "data");
  fs::create_directories(out_dir / "figures");

  // The series names are used as keys by the script; a name must be unique per panel.
  std::string csv = "panel,series,x,y,y_low,y_high\n";
  bool any_point = false;
  for (std::size_t p = 0; p < fig.panels.size(); ++p)
    for (const Series& s : fig.panels[p].series)
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        const bool band = s.lo.size() == s.x.size() && s.hi.size() == s.x.size();
        csv += fmt::format("{},{},{},{},{},{}\n", p + 1, csv_field(s.name), number(s.x[i]),
                           number(s.y[i]), band ? number(s.lo[i]) : "", band ? number(s.hi[i]) : "");
        any_point = any_point || (std::isfinite(s.x[i]) && std::isfinite(s.y[i]));
      }
  write_file_atomically(out_dir / fig.data_file, csv);
  if (!any_point) {
    fig.error = "no data points to draw (see the problems listed at the top)";
    return false;
  }

  const int rows = static_cast<int>((fig.panels.size() + static_cast<std::size_t>(fig.columns) - 1) /
                                    static_cast<std::size_t>(fig.columns));
  const fs::path svg_tmp = out_dir / ("figures/" + fig.id + ".svg.tmp");
  const fs::path script_path = out_dir / ("figures/" + fig.id + ".gp");
  const fs::path log_path = out_dir / ("figures/" + fig.id + ".log");
  std::string gp;
  gp += "# Drawn by `rotcheck report` from " + fig.data_file + "; rerun: gnuplot figures/" +
        fig.id + ".gp\n";
  gp += "set encoding utf8\n";
  // The shared legend's strip: as many rows as its entries need at the figure's width (an
  // entry ≈ 8 px per character of its name + 70 px for the sample and the gaps, at 13 px
  // DejaVu Sans), 26 px per row; at least two rows' room.
  int key_rows = 2;
  if (fig.shared_key) {
    std::vector<std::string> names;
    std::size_t longest = 0;
    for (const Panel& panel : fig.panels)
      for (const Series& series : panel.series)
        if (std::find(names.begin(), names.end(), series.name) == names.end()) {
          names.push_back(series.name);
          longest = std::max(longest, series.name.size());
        }
    for (const Panel& panel : fig.panels)
      for (const auto& guide : panel.guides)
        if (std::find(names.begin(), names.end(), guide.second) == names.end()) {
          names.push_back(guide.second);
          longest = std::max(longest, guide.second.size());
        }
    const int per_row = std::max(1, (fig.width - 40) / (static_cast<int>(longest) * 8 + 70));
    key_rows = std::max(2, static_cast<int>((names.size() + static_cast<std::size_t>(per_row) - 1) / static_cast<std::size_t>(per_row)));
  }
  const int key_strip = fig.shared_key ? 26 * key_rows + 8 : 0;  // px
  const int total_height = fig.row_height * rows + key_strip;
  gp += fmt::format("set terminal svg size {},{} font \"DejaVu Sans,13\" enhanced background rgb \"white\"\n",
                    fig.width, total_height);
  gp += "set output " + gp_string(svg_tmp.string()) + "\n";
  const std::string data = gp_string((out_dir / fig.data_file).string());
  if (fig.shared_key) gp += "set multiplot\n";
  else if (fig.panels.size() > 1)
    gp += fmt::format("set multiplot layout {},{}\n", rows, fig.columns);
  std::vector<std::pair<std::string, std::string>> key_items;  // shared key: (title, plot item), first of each title
  // Each panel's plot area, in the SVG's pixels (GPVAL_TERM_*: x from the left, y from the
  // bottom), for the page's layout check: no text may sit over a plot area (ReaderView tests).
  const fs::path areas_path = out_dir / ("figures/" + fig.id + ".areas");
  const std::string areas = gp_string(areas_path.string());
  for (std::size_t p = 0; p < fig.panels.size(); ++p) {
    const Panel& panel = fig.panels[p];
    gp += "reset\nset datafile separator comma\nset samples 120\nset grid lc rgb \"#dddddd\"\n";
    gp += "set key outside right top vertical Left reverse noenhanced box lc rgb \"#bbbbbb\" spacing 1.2 width 1\n";
    gp += "set border lc rgb \"#333333\"\n";
    if (fig.shared_key) {
      const int col = static_cast<int>(p) % fig.columns, row = static_cast<int>(p) / fig.columns;
      gp += fmt::format("set origin {:.6f},{:.6f}\nset size {:.6f},{:.6f}\n", static_cast<double>(col) / fig.columns,
                        static_cast<double>(key_strip + (rows - 1 - row) * fig.row_height) / total_height,
                        1.0 / fig.columns, static_cast<double>(fig.row_height) / total_height);
    }
    if (!panel.title.empty()) gp += "set title " + gp_string(panel.title) + " noenhanced\n";
    gp += "set xlabel " + gp_string(panel.xlabel) + " noenhanced\n";
    gp += "set ylabel " + gp_string(panel.ylabel) + " noenhanced\n";
    // Log axes: decades only, no minor tics (over 16 decades they are clutter, and each is an
    // element of the page).
    if (panel.logx) gp += "set logscale x\nset format x \"10^{%T}\"\nset mxtics 1\n";
    if (panel.logy) gp += "set logscale y\nset format y \"10^{%T}\"\nset mytics 1\n";
    gp += panel.settings;
    if (fig.shared_key) gp += "unset key\n";
    std::vector<std::string> items;
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
      const Series& series = panel.series[s];
      // A series with no point the axes can show (all NaN, or nothing positive on a log
      // axis) is left out of the plot and of the legend, and named in the caption.
      std::size_t drawable = 0;
      for (std::size_t i = 0; i < series.x.size(); ++i)
        drawable += std::isfinite(series.x[i]) && std::isfinite(series.y[i]) && (!panel.logx || series.x[i] > 0) &&
                    (!panel.logy || series.y[i] > 0);
      if (drawable == 0) {
        fig.undrawn.push_back((panel.title.empty() ? "" : panel.title + ": ") + series.name);
        continue;
      }
      const int c = series.color >= 0 ? series.color : static_cast<int>(s);
      const std::string colour = kPalette[static_cast<std::size_t>(c) % std::size(kPalette)];
      const std::string filter =
          fmt::format("(strcol(1) eq \"{}\" && strcol(2) eq {})", p + 1, gp_string(series.name));
      if (series.with == "heatmap") {
        items.push_back(fmt::format("{} skip 1 using 3:({} ? $4 : NaN):(0.5):(0.5):5 with boxxyerror fs solid 1.0 noborder "
                                    "fc palette notitle",
                                    data, filter));
        items.push_back(fmt::format("{} skip 1 using 3:({} ? $4 : NaN):($6 >= 1e299 ? \"∞\" : $6 >= 99.5 ? sprintf(\"%.0f\", $6) : "
                                    "sprintf(\"%.1f\", $6)) with labels font \",9\" tc rgb \"#1b1b1b\" notitle",
                                    data, filter));
        continue;
      }
      const bool band = !series.lo.empty() && series.lo.size() == series.x.size();
      if (band)
        items.push_back(fmt::format(
            "{} skip 1 using 3:({} ? $5 : NaN):6 with filledcurves fs transparent solid 0.15 "
            "noborder lc rgb \"{}\" notitle",
            data, filter, colour));
      std::string style = series.with;
      // Markers on about eight points of a line: enough to tell the series apart, few
      // enough to keep the SVG small (each marker is an element of the page).
      if (style == "linespoints")
        style = fmt::format("linespoints pt {} ps 0.8 pointinterval {}", 5 + 2 * (s % 4), std::max<std::size_t>(1, drawable / 8));
      items.push_back(fmt::format("{} skip 1 using 3:({} ? $4 : NaN) with {} lw 1.8 dt {} lc rgb \"{}\" title {} noenhanced",
                                  data, filter, style, series.dash, colour, gp_string(series.name)));
      if (std::none_of(key_items.begin(), key_items.end(), [&](const auto& k) { return k.first == series.name; }))
        key_items.push_back({series.name, fmt::format("NaN with {} lw 1.8 dt {} lc rgb \"{}\" title {} noenhanced",
                                                      series.with == "linespoints" ? fmt::format("linespoints pt {} ps 0.8", 5 + 2 * (s % 4)) : series.with,
                                                      series.dash, colour, gp_string(series.name))});
    }
    // Guides: each its own dash pattern and grey, so the legend tells them apart
    // (N·u dashed dark, √N·u dotted lighter, ...).
    constexpr const char* kGuideColour[] = {"#333333", "#8c8c8c", "#a0522d", "#6a5acd"};
    constexpr int kGuideDash[] = {2, 3, 4, 5};
    for (std::size_t g = 0; g < panel.guides.size(); ++g) {
      const std::string look = fmt::format("with lines lw 1.4 dt {} lc rgb \"{}\" title {} noenhanced", kGuideDash[g % 4],
                                           kGuideColour[g % 4], gp_string(panel.guides[g].second));
      items.push_back(panel.guides[g].first + " " + look);
      if (std::none_of(key_items.begin(), key_items.end(), [&](const auto& k) { return k.first == panel.guides[g].second; }))
        key_items.push_back({panel.guides[g].second, "NaN " + look});
    }
    if (items.empty()) items.push_back("NaN notitle");  // nothing drawable: an empty frame, named in the caption
    gp += "plot ";
    for (std::size_t i = 0; i < items.size(); ++i) gp += (i ? ", \\\n     " : "") + items[i];
    gp += "\n";
    gp += fmt::format("set print {}\nprint sprintf(\"%.2f %.2f %.2f %.2f\", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, "
                      "GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)\nunset print\n", p == 0 ? areas : areas + " append");
  }
  if (fig.shared_key && !key_items.empty()) {
    // The shared legend: every kind of series once, in a strip under the panels.
    gp += fmt::format("reset\nset origin 0,0\nset size 1,{:.6f}\nunset border\nunset tics\nset xrange [0:1]\nset yrange [0:1]\n"
                      "set lmargin 2\nset rmargin 2\nset tmargin 0\nset bmargin 0\n"
                      "set key center center horizontal noenhanced box lc rgb \"#bbbbbb\" spacing 1.1 samplen 3 width 1 maxrows {}\nplot ",
                      static_cast<double>(key_strip) / total_height, key_rows);
    for (std::size_t i = 0; i < key_items.size(); ++i) gp += (i ? ", " : "") + key_items[i].second;
    gp += "\n";
  }
  if (fig.shared_key || fig.panels.size() > 1) gp += "unset multiplot\n";
  gp += "set output\n";
  write_file_atomically(script_path, gp);

  std::error_code ec;
  fs::remove(svg_tmp, ec);
  const std::string command = shell_quote(gnuplot) + " " + shell_quote(script_path.string()) +
                              " >/dev/null 2>" + shell_quote(log_path.string());
  const int status = std::system(command.c_str());
  const std::string log = read_all(log_path);
  fs::remove(log_path, ec);
  const bool exited_ok = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::string svg = fs::exists(svg_tmp) ? read_all(svg_tmp) : std::string();
  if (!exited_ok || svg.find("<svg") == std::string::npos || svg.find("</svg>") == std::string::npos) {
    const std::string first = log.substr(0, 600);
    fig.error = !exited_ok
                    ? fmt::format("gnuplot failed (exit status {}) on {}: {}",
                                  status == -1 ? -1 : WEXITSTATUS(status), "figures/" + fig.id + ".gp", first)
                    : fmt::format("gnuplot wrote an empty or incomplete SVG for {}: {}",
                                  "figures/" + fig.id + ".gp", first);
    fs::remove(svg_tmp, ec);
    fs::remove(areas_path, ec);
    return false;
  }
  fs::rename(svg_tmp, out_dir / fig.svg_file);
  for (std::istringstream lines(log); std::getline(lines, fig.warnings);) {
    // Keep only the gnuplot warnings (a series with no positive values on a log axis, say).
    if (fig.warnings.find("arning") != std::string::npos) break;
    fig.warnings.clear();
  }

  // Inline: drop the XML prologue, make ids unique per figure, give it a title.
  svg = svg.substr(svg.find("<svg"));
  {
    // The plot areas as an attribute of the <svg> element: "x0 y0 x1 y1;..." in viewBox pixels.
    const double height = static_cast<double>(total_height);
    std::string attr;
    std::istringstream in(read_all(areas_path));
    for (double x0, x1, y0, y1; in >> x0 >> x1 >> y0 >> y1;)
      attr += fmt::format("{}{:.1f} {:.1f} {:.1f} {:.1f}", attr.empty() ? "" : ";", x0, height - y1, x1, height - y0);
    svg.insert(4, " data-plot-areas=\"" + attr + "\"");
  }
  fs::remove(areas_path, ec);
  replace_all(svg, "id=\"", "id=\"" + fig.id + "-");
  replace_all(svg, "url(#", "url(#" + fig.id + "-");
  replace_all(svg, "href=\"#", "href=\"#" + fig.id + "-");
  std::string title;
  for (char c : fig.title) title += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
  replace_all(svg, "<title>Gnuplot</title>", "<title>" + title + "</title>");
  fig.svg = std::move(svg);
  return true;
}

}  // namespace rot::reports
